// Contact sheets: a sweep (sweep.h) with a [sheet] table laid out as one labelled grid image,
// with the gallery's canvas and font (gallery/figure.h composeFigure). docs/batch.md has the
// table's keys.
//
// Layering: the gallery library (shadelab_gallery) knows figures, their composition and the
// special panels (plots, difference images, zooms, wireframes, error maps); it knows nothing of
// sweeps. This layer (shadelab_batch, above it) reads sweeps and [sheet] tables and builds a
// gallery Figure from them; the gallery's figures are such files (scenes/gallery/*.sheet.toml),
// so the list of figures and writeGallery live here too (gallery_figures.h), and a figure that
// needs a special panel has a function of the gallery library (gallery/special_panels.h) applied
// to the figure built from its file. So the dependency is batch -> gallery, never back.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "shadelab/batch/batch_runner.h"
#include "shadelab/batch/sweep.h"
#include "shadelab/gallery/figure.h"
#include "shadelab/image/image.h"

namespace shadelab {

// Where a group of axes puts a panel: the axes' values, the first varying slowest.
struct SheetPlace {
    std::vector<std::size_t> axes;  // indices into Sweep::axes
};

// An explicit section ([[sheet.section]]): the next `panels` jobs in job order.
struct SheetSectionSpec {
    std::string heading;
    std::size_t panels = 0;
    int columns = 0;                     // 0: all its panels in one row
    std::vector<std::string> rowLabels;  // as given
};

// The most panels a sheet takes: they are all in memory at once, and the sheet is one image.
constexpr std::size_t kMaxSheetPanels = 4096;

// The [sheet] table, read and checked.
struct SheetSpec {
    std::string title;    // drawn at the top; default: the sweep file's stem
    std::string caption;  // for an index page (the gallery's index.html); not drawn
    std::string output;   // the sheet's image, relative to the batch's folder: "sheet.png"
    SheetPlace columns, rows, sections;
    int columnCount = 0;     // columns = N: the panels of a section in job order, N to a row
    int sectionsPerRow = 0;  // 0: every section side by side
    std::string label, rowLabel, heading;            // templates; empty: the defaults
    std::vector<std::string> rowLabels;              // explicit row labels (with columns = N)
    std::vector<SheetSectionSpec> explicitSections;  // [[sheet.section]]
};

// Reads sweep.sheet (which must be there). Throws Error(Input) "FILE:LINE:COLUMN: [sheet] KEY:
// ..." for more than kMaxSheetPanels jobs, an unknown key (with a did-you-mean), a value of the
// wrong type, an axis that is not swept, an axis named twice, an axis with several values that has
// no place in the sheet, an unknown template field, or an output that would leave the batch's
// folder.
SheetSpec readSheet(const Sweep& sweep);

// The label a value shows by default: the file's label, else the flag and value
// ("--shininess 16"); a mesh shows its text.
std::string defaultValueLabel(const SweepAxis& axis, const SweepValue& value);

// The sheet as a gallery Figure: images[i] is job i's image (every job of the sweep, in order).
// Labels from the templates or the defaults.
Figure sheetFigure(const Sweep& sweep, const SheetSpec& spec, std::vector<Image> images);

// `shadelab batch SWEEP -o DIR` for a sweep with a [sheet]: made before the runner (it sets
// options.onImage, so that the panels of jobs without an output file come to it), finished
// after the run. With an output template the panels are files too, and the sheet reads them
// back. Rerun rules as for jobs: an existing sheet is kept unless options.force; without a
// template its panels exist only in it, so then nothing at all is rendered (skipsJobs()).
// With --shard (shardCount > 1) a shard has only some panels: it writes its panel files and no
// sheet, and an unsharded run afterwards assembles the sheet from the files.
class ContactSheetRun {
public:
    // Throws Error(Input) for a bad [sheet] (readSheet) or a job output that is the sheet's,
    // Error(Usage) for shards of a sweep without an output template.
    ContactSheetRun(const Sweep& sweep, BatchOptions& options);

    const SheetSpec& spec() const { return spec_; }
    // DIR/output.
    const std::string& path() const { return path_; }
    // Nothing to render: the sheet exists, its panels are in no file, and no --force.
    bool skipsJobs() const { return skipsJobs_; }

    enum class Outcome { Written, Kept, NotMade };
    struct Result {
        Outcome outcome = Outcome::NotMade;
        std::string message;  // why it was not made (a failed panel, a panel file unreadable)
    };
    // After the run: composes the panels and writes the sheet atomically (or keeps it, or says
    // why not). Throws Error(Output) when the sheet cannot be written.
    Result finish(const BatchSummary& summary);

private:
    Sweep sweep_;
    SheetSpec spec_;
    std::string dir_, path_;
    bool force_ = false, sharded_ = false, exists_ = false, skipsJobs_ = false;
    std::shared_ptr<std::vector<Image>> images_;
};

}  // namespace shadelab
