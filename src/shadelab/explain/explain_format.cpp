// An explanation as text and as JSON.
#include "shadelab/explain/pixel_explain.h"

namespace shadelab {

std::string explanationText(const PixelExplanation&) { return {}; }
std::string explanationJson(const PixelExplanation&) { return "{}"; }

}  // namespace shadelab
