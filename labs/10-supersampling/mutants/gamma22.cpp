// LAB10 mutant 'gamma22': uses the pure power gamma 2.2 instead of the piecewise sRGB curve
#include "../lab10.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab10 {
namespace {

// No linear toe and the wrong exponent: dark values are encoded far too bright
// (linear 0.001: 0.043 instead of 0.013) and 0.5 encodes to code 186 instead of 188.
float linear_to_srgb(float c) { return std::pow(std::clamp(c, 0.0f, 1.0f), 1.0f / 2.2f); }

float srgb_to_linear(float c) { return std::pow(std::clamp(c, 0.0f, 1.0f), 2.2f); }

Table make() { return Table{nullptr, nullptr, nullptr, nullptr, nullptr, linear_to_srgb, srgb_to_linear}; }

}  // namespace
}  // namespace rlab::labs::lab10

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab10::Table, "mutant:gamma22",
                        "uses the pure power gamma 2.2 instead of the piecewise sRGB curve", rlab::labs::lab10::make);
