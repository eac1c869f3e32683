// Jobs as a TOML sweep: a base scene, meshes (a list, globs allowed), views and parameters to
// vary, expanded as a Cartesian product (the mesh outermost, then the views, then [sweep], each
// in file order, the last varying fastest), with an output name template. docs/batch.md has the
// format; `shadelab batch --list FILE` prints the expanded jobs.
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "shadelab/batch/batch_job.h"

namespace shadelab {

// One value of a swept axis: the options it sets (one, or several for a value written as a table)
// and its label.
struct SweepValue {
    std::string text;   // the value as the CLI's text ("16", "0.2", "phong"), for templates
    std::string label;  // for a contact sheet: the file's label, else text
    // (key, CLI text) pairs this value sets, in order; keys as in a JSON Lines job.
    std::vector<std::pair<std::string, std::string>> options;
};

struct SweepAxis {
    std::string name;  // "mesh", "azimuth", "shininess", ...: the template field
    std::vector<SweepValue> values;
};

struct Sweep {
    std::string path;                   // the sweep file
    std::string baseDir;                // its folder: paths in it are relative to this
    std::vector<std::string> baseArgs;  // --scene and the fixed [options], as render arguments
    std::vector<SweepAxis> axes;        // in product order
    std::string outputTemplate;  // "{mesh}/{azimuth}_{shininess}.png"; may be empty with a sheet
    std::optional<toml::table> sheet;  // the [sheet] table, read by contact_sheet.h
};

// Reads and checks a sweep file. Throws Error(Input) naming the file and the key (and line) for
// a bad value, an unknown template field, a name that would leave the batch's folder, or two jobs
// with the same output.
Sweep loadSweep(const std::string& path);

// The job's position on each axis (mixed radix over the axes' sizes).
std::vector<std::size_t> sweepCoordinates(const Sweep& sweep, std::size_t index);

class SweepJobs final : public JobSource {
public:
    explicit SweepJobs(Sweep sweep) : sweep_(std::move(sweep)) {}
    std::size_t size() const override;
    BatchJob job(std::size_t i) const override;
    const Sweep& sweep() const { return sweep_; }

private:
    Sweep sweep_;
};

}  // namespace shadelab
