// Jobs as JSON Lines (jsonl_jobs.h): each line's keys become `shadelab render` arguments, with
// the values written as the CLI's text by the same rules as the Python package's keywords
// (python/shadelab/_options.py), so that one value means one thing in every front end.
#include "shadelab/batch/jsonl_jobs.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/mesh/mesh_loader.h"
#include "shadelab/scene/parameter_table.h"

namespace shadelab {

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

// A job's problem: the message that the report and the error line carry.
struct JobProblem {
    std::string message;
};

[[noreturn]] void jobError(const std::string& message) { throw JobProblem{message}; }

// The options of `render`, `bench` and `view` that are not render parameters: a job is one
// image, and the batch command has its own --stats and -o.
std::optional<std::string> refusedKeyReason(const std::string& key) {
    if (key == "o") return std::string("the output of a job is its \"output\" key");
    if (key == "stats") return std::string("give shadelab batch --stats for every job's counters");
    if (key == "frames" || key == "script" || key == "help" || key == "show-tjunctions")
        return std::string("it is an option of a command, not of a render");
    return std::nullopt;
}

std::string shortJson(const Json& value) {
    std::string text = value.dump();
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    return text;
}

// A JSON number as the CLI's text: an integer in decimal, any other number as the shortest text
// that reads back to the same double (Python's repr, which the package writes), and a whole
// number given as a float, where a whole number is wanted, as that whole number.
std::string numberText(const Json& value) {
    if (value.is_number_integer()) return std::to_string(value.get<long long>());
    if (value.is_number_unsigned()) return std::to_string(value.get<unsigned long long>());
    return formatDouble(value.get<double>());
}

// The CLI's text for a value of an option of type type (null: a key that is no row, whose value
// is passed as text for the parser's message).
std::string valueText(const std::string& name, const Parameter* row, const Json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return value.get<bool>() ? "on" : "off";
    if (value.is_number()) return numberText(value);
    if (value.is_array()) {
        bool terms = row && row->type == ParamType::Terms;
        std::string text;
        for (const Json& item : value) {
            bool ok = terms ? item.is_string() : item.is_number();
            if (!ok)
                jobError(name + ": expected " +
                         (terms ? "an array of term names" : "an array of numbers") + ", got " +
                         shortJson(value));
            if (!text.empty()) text += ',';
            text += terms ? item.get<std::string>() : numberText(item);
        }
        if (row && row->type == ParamType::Size) {
            if (value.size() != 2)
                jobError(name + ": expected [width, height] or \"WxH\", got " + shortJson(value));
            text = numberText(value[0]) + "x" + numberText(value[1]);
        }
        return text;
    }
    jobError(name + ": expected a string, a number, a boolean or an array, got " +
             shortJson(value));
}

// One light as --light's text: a string as it is, an object as its [[light]] keys.
std::string lightText(const Json& light) {
    if (light.is_string()) return light.get<std::string>();
    if (!light.is_object())
        jobError("light: expected a string, an object or an array of them, got " +
                 shortJson(light));
    std::string text;
    for (const auto& [key, value] : light.items()) {
        const Parameter* row = findParameter("light", key);
        if (!text.empty()) text += ' ';
        // An unknown key goes to the CLI's parser as it is, for its message.
        text += key + "=" + valueText("light " + key, row, value);
    }
    return text;
}

std::string resolvePath(const std::string& path, const std::string& baseDir) {
    if (path.empty() || baseDir.empty() || fs::path(path).is_absolute()) return path;
    return (fs::path(baseDir) / path).lexically_normal().string();
}

std::string stringValue(const std::string& name, const Json& value) {
    if (!value.is_string()) jobError(name + ": expected a file name, got " + shortJson(value));
    std::string text = value.get<std::string>();
    if (text.empty()) jobError(name + ": expected a file name, got \"\"");
    if (text.find('\0') != std::string::npos) jobError(name + ": contains a NUL character");
    return text;
}

void readJob(std::string_view line, const std::string& baseDir, BatchJob& job) {
    Json object;
    try {
        object = Json::parse(line.begin(), line.end());
    } catch (const Json::parse_error& e) {
        // nlohmann's what() starts with "[json.exception.parse_error.101] parse error at ...".
        std::string what = e.what();
        std::size_t at = what.find("] ");
        jobError("malformed JSON: " + (at == std::string::npos ? what : what.substr(at + 2)));
    }
    if (!object.is_object()) jobError("expected a JSON object, got " + shortJson(object));
    std::optional<std::string> mesh, scene, output;
    std::vector<std::string> options, lights;
    for (const auto& [rawKey, value] : object.items()) {
        std::string key = rawKey;
        for (char& c : key)
            if (c == '_') c = '-';
        if (key == "mesh") {
            mesh = stringValue(key, value);
        } else if (key == "scene") {
            scene = stringValue(key, value);
        } else if (key == "output") {
            output = stringValue(key, value);
        } else if (key == "depth" || key == "normal" || key == "object-id") {
            job.dataOutputs.push_back("--" + key);
            job.dataOutputs.push_back(stringValue(key, value));
        } else if (key == "light") {
            if (value.is_array()) {
                if (value.empty()) jobError("light: expected at least one light, got []");
                for (const Json& item : value) lights.push_back(lightText(item));
            } else {
                lights.push_back(lightText(value));
            }
        } else if (std::optional<std::string> reason = refusedKeyReason(key)) {
            jobError("'" + rawKey + "' is not an option of a batch job: " + *reason);
        } else {
            const Parameter* row = findParameterByFlag("--" + key);
            std::string text = valueText(rawKey, row, value);
            if (text.find('\0') != std::string::npos)
                jobError(rawKey + ": contains a NUL character");
            options.push_back("--" + key + "=" + text);
        }
    }
    if (!output) jobError("missing \"output\": the image's name under the batch folder");
    job.output = *output;
    if (scene) {
        job.args.push_back("--scene=" + resolvePath(*scene, baseDir));
        job.groupKey = job.args.back().substr(8);
    }
    for (std::string& option : options) job.args.push_back(std::move(option));
    for (const std::string& light : lights) job.args.push_back("--light=" + light);
    if (mesh) {
        std::string path = isPrimitiveSpec(*mesh) ? *mesh : resolvePath(*mesh, baseDir);
        // After "--", so that a name starting with '-' is still the mesh.
        job.args.push_back("--");
        job.args.push_back(path);
        job.groupKey = path;
    }
}

}  // namespace

BatchJob jobFromJson(std::string_view line, std::size_t index, const std::string& source,
                     const std::string& baseDir) {
    BatchJob job;
    job.index = index;
    job.source = source;
    try {
        readJob(line, baseDir, job);
    } catch (const JobProblem& problem) {
        job.error = source + ": " + problem.message;
        job.args.clear();
        job.dataOutputs.clear();
        job.groupKey.clear();
    }
    return job;
}

std::string jobToJson(const BatchJob& job) {
    Json object = Json::object();
    std::optional<std::string> mesh;
    Json lights = Json::array();
    Json options = Json::object();
    const std::vector<std::string>& args = job.args;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg == "--") {
            if (i + 1 < args.size()) mesh = args[i + 1];
            break;
        }
        if (arg.rfind("--", 0) != 0) {
            mesh = arg;  // a MESH given before the flags
            continue;
        }
        std::string key, value;
        std::size_t equals = arg.find('=');
        if (equals != std::string::npos) {
            key = arg.substr(2, equals - 2);
            value = arg.substr(equals + 1);
        } else {
            key = arg.substr(2);
            const Parameter* row = findParameterByFlag(arg);
            bool bare =
                row && row->bareFlag && (i + 1 == args.size() || args[i + 1].rfind("-", 0) == 0);
            if (bare) {
                value = "on";
            } else if (i + 1 < args.size()) {
                value = args[++i];
            }
        }
        if (key == "light") {
            lights.push_back(value);
        } else if (key == "scene") {
            // Absolute, so that the printed job reads the same file from any folder.
            object["scene"] = fs::absolute(value).lexically_normal().string();
        } else {
            options[key] = value;
        }
    }
    if (mesh)
        object["mesh"] =
            isPrimitiveSpec(*mesh) ? *mesh : fs::absolute(*mesh).lexically_normal().string();
    for (const auto& [key, value] : options.items()) object[key] = value;
    if (!lights.empty()) object["light"] = lights;
    object["output"] = job.output;
    for (std::size_t i = 0; i + 1 < job.dataOutputs.size(); i += 2)
        object[job.dataOutputs[i].substr(2)] = job.dataOutputs[i + 1];
    return object.dump();
}

// --- JsonlJobs ------------------------------------------------------------------------------

namespace {

bool isBlank(std::string_view line) {
    return line.find_first_not_of(" \t\r") == std::string_view::npos;
}

std::string folderOf(const std::string& path) { return fs::path(path).parent_path().string(); }

}  // namespace

JsonlJobs::JsonlJobs(const std::string& path) : path_(path) {
    if (path == "-") {
        // Standard input cannot be read twice, so its jobs are held in memory; paths in them are
        // relative to the current folder.
        std::string line;
        std::size_t number = 0;
        while (std::getline(std::cin, line)) {
            ++number;
            if (isBlank(line)) continue;
            lines_.push_back(line);
            lineNumbers_.push_back(number);
        }
        if (std::cin.bad()) throwInputError("-: cannot read standard input");
        return;
    }
    baseDir_ = folderOf(path);
    std::ifstream in(path, std::ios::binary);
    if (!in || fs::is_directory(path))
        throwInputError(path +
                        ": cannot open: " + std::strerror(fs::is_directory(path) ? EISDIR : errno));
    // Only where each line starts is kept: a job is read again from the file when it is run.
    std::string line;
    std::size_t number = 0, offset = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!isBlank(line)) {
            offsets_.push_back(offset);
            lineNumbers_.push_back(number);
        }
        offset += line.size() + 1;
    }
    if (in.bad()) throwInputError(path + ": cannot read: " + std::strerror(errno));
}

JsonlJobs::JsonlJobs(std::vector<std::string> lines, std::string baseDir)
    : path_("jobs"), baseDir_(std::move(baseDir)), lines_(std::move(lines)) {
    for (std::size_t i = 0; i < lines_.size(); ++i) lineNumbers_.push_back(i + 1);
}

std::size_t JsonlJobs::size() const { return offsets_.empty() ? lines_.size() : offsets_.size(); }

BatchJob JsonlJobs::job(std::size_t i) const {
    std::string source = path_ + ":" + std::to_string(lineNumbers_.at(i));
    if (offsets_.empty()) return jobFromJson(lines_.at(i), i, source, baseDir_);
    std::ifstream in(path_, std::ios::binary);
    std::string line;
    if (!in.seekg(static_cast<std::streamoff>(offsets_.at(i))) || !std::getline(in, line))
        throwInputError(path_ + ": cannot read: the file changed while the batch ran");
    return jobFromJson(line, i, source, baseDir_);
}

}  // namespace shadelab
