// The parameter table as text a person reads: the sections of `shadelab render --help` and the
// tables of docs/cli.md, made from the rows (flag, hint, help, rule, default), so that neither
// can drift from the code. The command's own options and examples are the CLI's.
#pragma once

#include <string>
#include <string_view>

#include "shadelab/scene/parameter_table.h"

namespace shadelab {

// "  --crease DEG             split normals ... [180]": left, then help from column 27, broken
// at spaces to at most 96 characters, with value (the default) in brackets when not empty.
void appendHelpLine(std::string& out, std::string_view indent, const std::string& left,
                    const std::string& help, const std::string& value);

// The Output, Shading, Camera, Lights (with every [[light]] key) and Material sections of the
// help, one line per flag.
std::string parameterHelpText();

// The keys of each scene-file table, wrapped; objectKeys (the [[object]] lines, which are not
// parameters) goes before [object.material].
std::string sceneFileKeysText(std::string_view objectKeys);

// The same sections as Markdown tables (flag, scene-file key, value, default, script step, help)
// and a table of the light keys.
std::string parameterMarkdown();

}  // namespace shadelab
