// Contact sheets (contact_sheet.h): the [sheet] table read and checked, the sweep's jobs placed
// in sections, rows and columns by their coordinates on the axes, and the labels filled in from
// templates or from the values' flags.
#include "shadelab/batch/contact_sheet.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <mutex>
#include <string_view>

#include "shadelab/batch/atomic_output.h"
#include "shadelab/core/error.h"
#include "shadelab/core/text_parse.h"
#include "shadelab/image/image_file.h"
#include "shadelab/image/png_io.h"

namespace shadelab {
namespace {

constexpr std::array<std::string_view, 12> kSheetKeys{
    "title", "caption",   "output",  "columns",    "rows",   "sections", "sections_per_row",
    "label", "row_label", "heading", "row_labels", "section"};
constexpr std::array<std::string_view, 4> kSectionKeys{"heading", "panels", "columns",
                                                       "row_labels"};

// Where key is in the sweep file, "LINE:COLUMN", or "" when the file no longer reads. The
// Sweep's copy of the table has no source positions (toml++ does not copy them), so the file
// is read again, only for a message.
std::string keyPosition(const Sweep& sweep, const std::string& key) {
    toml::table root;
    try {
        root = toml::parse_file(sweep.path);
    } catch (const toml::parse_error&) {
        return "";
    }
    const toml::table* sheet = root.get_as<toml::table>("sheet");
    if (!sheet) return "";
    toml::source_position at = sheet->source().begin;
    auto keyIn = [&](const toml::table& table, std::string_view name) {
        for (auto&& [k, v] : table)
            if (k.str() == name) {
                at = k.source().begin;
                return true;
            }
        return false;
    };
    std::string_view name = key;
    if (name.rfind("section.", 0) == 0) {
        name.remove_prefix(8);
        if (const toml::array* sections = sheet->get_as<toml::array>("section"))
            for (const toml::node& item : *sections)
                if (const toml::table* t = item.as_table(); t && keyIn(*t, name)) break;
    } else if (const toml::array* sections = sheet->get_as<toml::array>("section");
               name == "section" && sections && !sections->empty()) {
        at = sections->get(0)->source().begin;
    } else {
        keyIn(*sheet, name);
    }
    if (at.line == 0) return "";
    return std::to_string(at.line) + ":" + std::to_string(at.column);
}

// "a.toml:12:1: [sheet] columns: ..." naming the key, at its line (or the [sheet] line when
// the key is not in the file).
[[noreturn]] void sheetError(const Sweep& sweep, const toml::node*, const std::string& key,
                             const std::string& message) {
    std::string where = sweep.path;
    std::string position = keyPosition(sweep, key);
    if (!position.empty()) where += ":" + position;
    throw Error(ErrorKind::Input,
                where + ": [sheet]" + (key.empty() ? "" : " " + key) + ": " + message);
}

std::size_t findAxis(const Sweep& sweep, std::string_view name) {
    for (std::size_t i = 0; i < sweep.axes.size(); ++i)
        if (sweep.axes[i].name == name) return i;
    return sweep.axes.size();
}

std::string axisNames(const Sweep& sweep) {
    std::string names;
    for (const SweepAxis& axis : sweep.axes) names += (names.empty() ? "" : ", ") + axis.name;
    return names.empty() ? "none" : names;
}

std::string stringValue(const Sweep& sweep, const toml::node& node, const std::string& key) {
    if (!node.is_string()) sheetError(sweep, &node, key, "expected a string");
    return *node.value<std::string>();
}

int positiveInteger(const Sweep& sweep, const toml::node& node, const std::string& key) {
    std::optional<std::int64_t> v = node.value<std::int64_t>();
    if (!node.is_integer() || !v || *v < 1 || *v > 100000)
        sheetError(sweep, &node, key, "expected a whole number from 1 to 100000");
    return static_cast<int>(*v);
}

std::vector<std::string> stringList(const Sweep& sweep, const toml::node& node,
                                    const std::string& key) {
    const toml::array* array = node.as_array();
    if (!array) sheetError(sweep, &node, key, "expected a list of strings");
    std::vector<std::string> out;
    for (const toml::node& item : *array) out.push_back(stringValue(sweep, item, key));
    return out;
}

// An axis name or a list of them: the axes that give a panel its section, row or column.
SheetPlace readPlace(const Sweep& sweep, const toml::node& node, const std::string& key,
                     std::vector<bool>& used) {
    std::vector<std::string> names;
    if (node.is_string())
        names.push_back(*node.value<std::string>());
    else if (node.is_array())
        names = stringList(sweep, node, key);
    else
        sheetError(sweep, &node, key, "expected an axis name or a list of them");
    SheetPlace place;
    for (const std::string& name : names) {
        std::size_t axis = findAxis(sweep, name);
        if (axis == sweep.axes.size()) {
            std::vector<std::string_view> known;
            for (const SweepAxis& a : sweep.axes) known.push_back(a.name);
            sheetError(sweep, &node, key,
                       "'" + name + "' is not a swept axis" + suggestion(name, known) +
                           " (the axes: " + axisNames(sweep) + ")");
        }
        if (used[axis]) sheetError(sweep, &node, key, "axis '" + name + "' is placed twice");
        used[axis] = true;
        place.axes.push_back(axis);
    }
    return place;
}

// The fields of a template: {axis} (the value's text), {axis.label} (its label); {{ and }} are
// braces. Calls field(name, label?) for each field and returns the text with them replaced.
template <typename Field>
std::string expandTemplate(std::string_view text, Field&& field) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
            out += c;
            ++i;
        } else if (c == '{') {
            std::size_t end = text.find('}', i);
            if (end == std::string_view::npos) throw std::invalid_argument("an unclosed '{'");
            std::string_view name = text.substr(i + 1, end - i - 1);
            bool label = false;
            if (name.size() > 6 && name.substr(name.size() - 6) == ".label") {
                label = true;
                name.remove_suffix(6);
            }
            out += field(name, label);
            i = end;
        } else if (c == '}') {
            throw std::invalid_argument("a '}' without '{' (write '}}' for a brace)");
        } else {
            out += c;
        }
    }
    return out;
}

void checkTemplate(const Sweep& sweep, const toml::node& node, const std::string& key) {
    std::string text = stringValue(sweep, node, key);
    try {
        expandTemplate(text, [&](std::string_view name, bool) -> std::string {
            if (findAxis(sweep, name) == sweep.axes.size())
                throw std::invalid_argument("unknown field {" + std::string(name) +
                                            "} (the axes: " + axisNames(sweep) + ")");
            return "";
        });
    } catch (const std::invalid_argument& e) {
        sheetError(sweep, &node, key, e.what());
    }
}

std::string expandFor(const Sweep& sweep, const std::string& text,
                      const std::vector<std::size_t>& coords) {
    return expandTemplate(text, [&](std::string_view name, bool label) {
        std::size_t axis = findAxis(sweep, name);
        const SweepValue& v = sweep.axes[axis].values[coords[axis]];
        return label ? v.label : v.text;
    });
}

// The position of a job in a place: mixed radix over the place's axes, the first slowest.
std::size_t placeIndex(const Sweep& sweep, const SheetPlace& place,
                       const std::vector<std::size_t>& coords) {
    std::size_t index = 0;
    for (std::size_t axis : place.axes)
        index = index * sweep.axes[axis].values.size() + coords[axis];
    return index;
}

std::size_t placeSize(const Sweep& sweep, const SheetPlace& place) {
    std::size_t n = 1;
    for (std::size_t axis : place.axes) n *= sweep.axes[axis].values.size();
    return n;
}

std::string placeLabel(const Sweep& sweep, const std::vector<std::size_t>& axes,
                       const std::vector<std::size_t>& coords, const char* separator) {
    std::string label;
    for (std::size_t axis : axes) {
        if (!label.empty()) label += separator;
        label += defaultValueLabel(sweep.axes[axis], sweep.axes[axis].values[coords[axis]]);
    }
    return label;
}

std::size_t jobCount(const Sweep& sweep) {
    std::size_t n = 1;
    for (const SweepAxis& axis : sweep.axes) n *= axis.values.size();
    return n;
}

void checkRowLabels(const Sweep& sweep, const toml::table& table, const SheetSpec& spec,
                    std::size_t rows) {
    if (!spec.rowLabels.empty() && spec.rowLabels.size() != rows)
        sheetError(sweep, table.get("row_labels"), "row_labels",
                   "gives " + std::to_string(spec.rowLabels.size()) + " labels for " +
                       std::to_string(rows) + (rows == 1 ? " row" : " rows"));
}

}  // namespace

std::string defaultValueLabel(const SweepAxis& axis, const SweepValue& value) {
    if (value.label != value.text || axis.name == "mesh") return value.label;
    return "--" + axis.name + " " + value.text;
}

SheetSpec readSheet(const Sweep& sweep) {
    if (!sweep.sheet) throw Error(ErrorKind::Input, sweep.path + ": no [sheet] table");
    const toml::table& table = *sweep.sheet;
    for (const auto& [key, node] : table) {
        std::string_view name = key.str();
        if (std::find(kSheetKeys.begin(), kSheetKeys.end(), name) == kSheetKeys.end())
            sheetError(sweep, &node, std::string(name),
                       "unknown key" + suggestion(name, kSheetKeys));
    }
    // Every panel is held in memory until the sheet is composed, and the sheet is one image.
    if (jobCount(sweep) > kMaxSheetPanels)
        sheetError(sweep, nullptr, "",
                   std::to_string(jobCount(sweep)) + " panels; a sheet holds at most " +
                       std::to_string(kMaxSheetPanels) +
                       " (split the sweep, or drop the [sheet] and give output = \"...\")");
    SheetSpec spec;
    spec.title = std::filesystem::path(sweep.path).stem().string();
    spec.output = "sheet.png";
    if (const toml::node* n = table.get("title")) spec.title = stringValue(sweep, *n, "title");
    if (const toml::node* n = table.get("caption"))
        spec.caption = stringValue(sweep, *n, "caption");
    if (const toml::node* n = table.get("output")) {
        spec.output = stringValue(sweep, *n, "output");
        std::filesystem::path p = std::filesystem::path(spec.output).lexically_normal();
        if (spec.output.empty() || p.is_absolute() || p.empty() || *p.begin() == "..")
            sheetError(sweep, n, "output",
                       "'" + spec.output + "' leaves the batch folder (give a relative path)");
        spec.output = p.string();
        try {
            imageFormatForPath(spec.output, ImageFormat::Auto);
        } catch (const Error& e) {
            sheetError(sweep, n, "output", e.what());
        }
    }
    if (const toml::node* n = table.get("sections_per_row"))
        spec.sectionsPerRow = positiveInteger(sweep, *n, "sections_per_row");
    for (const char* key : {"label", "row_label", "heading"})
        if (const toml::node* n = table.get(key)) checkTemplate(sweep, *n, key);
    if (const toml::node* n = table.get("label")) spec.label = *n->value<std::string>();
    if (const toml::node* n = table.get("row_label")) spec.rowLabel = *n->value<std::string>();
    if (const toml::node* n = table.get("heading")) spec.heading = *n->value<std::string>();
    if (const toml::node* n = table.get("row_labels"))
        spec.rowLabels = stringList(sweep, *n, "row_labels");

    std::vector<bool> used(sweep.axes.size(), false);
    const toml::node* columns = table.get("columns");
    const toml::node* rows = table.get("rows");
    const toml::node* sections = table.get("sections");
    const toml::node* explicitSections = table.get("section");
    if (columns && columns->is_integer())
        spec.columnCount = positiveInteger(sweep, *columns, "columns");
    else if (columns)
        spec.columns = readPlace(sweep, *columns, "columns", used);
    if (rows) {
        if (spec.columnCount > 0 || explicitSections)
            sheetError(sweep, rows, "rows",
                       "goes with columns naming axes (with columns = N or [[sheet.section]] the "
                       "panels fill the rows in job order: give row_labels)");
        spec.rows = readPlace(sweep, *rows, "rows", used);
    }
    if (sections) {
        if (explicitSections)
            sheetError(sweep, sections, "sections",
                       "give either sections = AXIS or [[sheet.section]] tables, not both");
        spec.sections = readPlace(sweep, *sections, "sections", used);
    }
    if (explicitSections) {
        const toml::array* array = explicitSections->as_array();
        if (!array || !array->is_array_of_tables())
            sheetError(sweep, explicitSections, "section", "expected [[sheet.section]] tables");
        std::size_t total = 0;
        for (const toml::node& item : *array) {
            const toml::table& t = *item.as_table();
            for (const auto& [key, node] : t) {
                std::string_view name = key.str();
                if (std::find(kSectionKeys.begin(), kSectionKeys.end(), name) == kSectionKeys.end())
                    sheetError(sweep, &node, "section." + std::string(name),
                               "unknown key" + suggestion(name, kSectionKeys));
            }
            SheetSectionSpec s;
            if (const toml::node* n = t.get("heading"))
                s.heading = stringValue(sweep, *n, "section.heading");
            const toml::node* panels = t.get("panels");
            if (!panels) sheetError(sweep, &item, "section", "needs panels = N (how many jobs)");
            s.panels = static_cast<std::size_t>(positiveInteger(sweep, *panels, "section.panels"));
            if (const toml::node* n = t.get("columns"))
                s.columns = positiveInteger(sweep, *n, "section.columns");
            if (const toml::node* n = t.get("row_labels"))
                s.rowLabels = stringList(sweep, *n, "section.row_labels");
            total += s.panels;
            spec.explicitSections.push_back(std::move(s));
        }
        if (total != jobCount(sweep))
            sheetError(sweep, explicitSections, "section",
                       "the sections hold " + std::to_string(total) + " panels, the sweep has " +
                           std::to_string(jobCount(sweep)) + " jobs");
        return spec;
    }
    if (spec.columnCount > 0) {
        std::size_t perSection = jobCount(sweep) / placeSize(sweep, spec.sections);
        std::size_t rowCount = (perSection + static_cast<std::size_t>(spec.columnCount) - 1) /
                               static_cast<std::size_t>(spec.columnCount);
        checkRowLabels(sweep, table, spec, rowCount);
        return spec;
    }
    // Axes with more than one value that no key places: the last goes to the columns, the one
    // before to the rows, the one before that to the sections, if those keys are not given.
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < sweep.axes.size(); ++i)
        if (!used[i] && sweep.axes[i].values.size() > 1) free.push_back(i);
    for (auto [node, place] : {std::pair{columns, &spec.columns}, std::pair{rows, &spec.rows},
                               std::pair{sections, &spec.sections}}) {
        if (node || free.empty()) continue;
        place->axes.push_back(free.back());
        free.pop_back();
    }
    if (!free.empty()) {
        std::string names;
        for (std::size_t axis : free)
            names += (names.empty() ? "'" : ", '") + sweep.axes[axis].name + "'";
        sheetError(sweep, nullptr, "columns",
                   "axis " + names +
                       " has no place in the sheet: name it in columns, rows or sections "
                       "(a list of axes is allowed), or give columns = N");
    }
    checkRowLabels(sweep, table, spec, placeSize(sweep, spec.rows));
    return spec;
}

Figure sheetFigure(const Sweep& sweep, const SheetSpec& spec, std::vector<Image> images) {
    std::size_t n = jobCount(sweep);
    if (images.size() != n)
        throw Error(ErrorKind::Input, sweep.path + ": the sheet needs " + std::to_string(n) +
                                          " panels, got " + std::to_string(images.size()));
    Figure figure;
    figure.name = std::filesystem::path(spec.output).stem().string();
    figure.title = spec.title;
    figure.caption = spec.caption;
    std::vector<std::vector<std::size_t>> coords(n);
    for (std::size_t i = 0; i < n; ++i) coords[i] = sweepCoordinates(sweep, i);
    // Panel labels: the template, else the values of the axes that differ between a section's
    // panels and are not shown as row labels.
    std::vector<std::size_t> labelAxes;
    bool byAxes = spec.columnCount == 0 && spec.explicitSections.empty();
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
        if (sweep.axes[a].values.size() < 2) continue;
        auto in = [&](const SheetPlace& p) {
            return std::find(p.axes.begin(), p.axes.end(), a) != p.axes.end();
        };
        if (byAxes ? in(spec.columns) : !in(spec.sections)) labelAxes.push_back(a);
    }
    auto panelLabel = [&](std::size_t i) {
        return spec.label.empty() ? placeLabel(sweep, labelAxes, coords[i], "\n")
                                  : expandFor(sweep, spec.label, coords[i]);
    };
    if (!spec.explicitSections.empty()) {
        std::size_t next = 0;
        for (const SheetSectionSpec& s : spec.explicitSections) {
            FigureSection section;
            section.heading = s.heading;
            section.columns = s.columns > 0 ? s.columns : static_cast<int>(s.panels);
            section.rowLabels = s.rowLabels;
            for (std::size_t k = 0; k < s.panels; ++k, ++next)
                section.panels.push_back({std::move(images[next]), panelLabel(next)});
            figure.sections.push_back(std::move(section));
        }
        figure.sectionsPerRow = spec.sectionsPerRow > 0 ? spec.sectionsPerRow
                                                        : static_cast<int>(figure.sections.size());
        return figure;
    }
    std::size_t sectionCount = placeSize(sweep, spec.sections);
    std::size_t columnCount = spec.columnCount > 0 ? static_cast<std::size_t>(spec.columnCount)
                                                   : placeSize(sweep, spec.columns);
    std::size_t rowCount = placeSize(sweep, spec.rows);
    figure.sections.resize(sectionCount);
    std::vector<std::vector<Panel>> grids(sectionCount);
    std::vector<std::vector<bool>> rowLabelled(sectionCount);
    for (std::size_t s = 0; s < sectionCount; ++s) {
        figure.sections[s].columns = static_cast<int>(columnCount);
        if (spec.columnCount == 0) {
            grids[s].resize(rowCount * columnCount);
            if (!spec.rows.axes.empty()) figure.sections[s].rowLabels.resize(rowCount);
            rowLabelled[s].assign(rowCount, false);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t s = placeIndex(sweep, spec.sections, coords[i]);
        FigureSection& section = figure.sections[s];
        if (section.heading.empty())
            section.heading = spec.heading.empty()
                                  ? placeLabel(sweep, spec.sections.axes, coords[i], ", ")
                                  : expandFor(sweep, spec.heading, coords[i]);
        Panel panel{std::move(images[i]), panelLabel(i)};
        if (spec.columnCount > 0) {
            grids[s].push_back(std::move(panel));
            continue;
        }
        std::size_t r = placeIndex(sweep, spec.rows, coords[i]);
        std::size_t c = placeIndex(sweep, spec.columns, coords[i]);
        grids[s][r * columnCount + c] = std::move(panel);
        if (!spec.rows.axes.empty() && !rowLabelled[s][r]) {
            section.rowLabels[r] = spec.rowLabel.empty()
                                       ? placeLabel(sweep, spec.rows.axes, coords[i], "\n")
                                       : expandFor(sweep, spec.rowLabel, coords[i]);
            rowLabelled[s][r] = true;
        }
    }
    for (std::size_t s = 0; s < sectionCount; ++s) {
        figure.sections[s].panels = std::move(grids[s]);
        if (!spec.rowLabels.empty()) figure.sections[s].rowLabels = spec.rowLabels;
    }
    figure.sectionsPerRow =
        spec.sectionsPerRow > 0 ? spec.sectionsPerRow : static_cast<int>(sectionCount);
    return figure;
}

ContactSheetRun::ContactSheetRun(const Sweep& sweep, BatchOptions& options)
    : sweep_(sweep), spec_(readSheet(sweep)), dir_(options.outputDir) {
    path_ = (std::filesystem::path(dir_) / spec_.output).string();
    force_ = options.force;
    sharded_ = options.shardCount > 1;
    bool templated = !sweep_.outputTemplate.empty();
    if (sharded_ && !templated)
        throw Error(ErrorKind::Usage,
                    sweep_.path +
                        ": --shard: a contact sheet needs every panel, and without an "
                        "output template its panels are not files; give output = "
                        "\"...\" in the sweep, or run it whole");
    SweepJobs jobs(sweep_);
    if (templated)
        for (std::size_t i = 0; i < jobs.size(); ++i)
            if (std::filesystem::path(jobs.job(i).output).lexically_normal() ==
                std::filesystem::path(spec_.output))
                throw Error(ErrorKind::Input, sweep_.path + ": job " + std::to_string(i) +
                                                  " writes " + spec_.output +
                                                  ", the sheet's output ([sheet] output)");
    exists_ = std::filesystem::exists(path_);
    skipsJobs_ = !sharded_ && exists_ && !force_ && !templated;
    images_ = std::make_shared<std::vector<Image>>(jobs.size());
    auto images = images_;
    auto mutex = std::make_shared<std::mutex>();
    options.onImage = [images, mutex](std::size_t index, Image image) {
        std::lock_guard lock(*mutex);
        if (index < images->size()) (*images)[index] = std::move(image);
    };
}

ContactSheetRun::Result ContactSheetRun::finish(const BatchSummary& summary) {
    Result result;
    if (sharded_) {
        result.message = spec_.output +
                         ": not made by a shard (run the sweep without --shard "
                         "to assemble it from the panel files)";
        return result;
    }
    if (exists_ && !force_) {
        result.outcome = Outcome::Kept;
        return result;
    }
    if (summary.failed > 0) {
        result.message = spec_.output + ": not made: " + std::to_string(summary.failed) + " of " +
                         std::to_string(images_->size()) + " panels failed";
        return result;
    }
    // Panels that went to files (rendered or skipped) are read back from them.
    SweepJobs jobs(sweep_);
    std::vector<Image>& images = *images_;
    for (std::size_t i = 0; i < images.size(); ++i) {
        if (images[i].width > 0) continue;
        BatchJob job = jobs.job(i);
        std::string file = (std::filesystem::path(dir_) / job.output).string();
        try {
            if (job.output.empty() ||
                imageFormatForPath(file, ImageFormat::Auto) != ImageFormat::Png)
                throw Error(ErrorKind::Input, "not a PNG file");
            images[i] = readPng(file);
        } catch (const Error& e) {
            result.message = spec_.output + ": not made: the panel of job " + std::to_string(i) +
                             " (" + (job.output.empty() ? "no file" : job.output) +
                             ") cannot be read back: " + e.what();
            return result;
        }
    }
    Image sheet = composeFigure(sheetFigure(sweep_, spec_, std::move(images)));
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
    PendingOutput pending(path_);
    try {
        writeImage(sheet, pending.writePath(), imageFormatForPath(path_, ImageFormat::Auto), 90, 1);
    } catch (const Error& e) {
        throw Error(ErrorKind::Output, pending.renamed(e.what()));
    }
    pending.commit();
    result.outcome = Outcome::Written;
    return result;
}

}  // namespace shadelab
