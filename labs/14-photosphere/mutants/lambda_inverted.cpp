// LAB14 mutant 'lambda_inverted': lambda = log2(texel angle / pixel angle): the sign flipped, the sharpest level where the view minifies
#include "../lab14.h"

#include <rlab/texture/texture.h>

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab14 {
namespace {

constexpr double kPi = 3.14159265358979323846;

float mip_lambda(float pixel_angle, int height) {
  const float texel_angle = height > 0 ? float(kPi / height) : 0.0f;
  return std::log2(texel_angle / pixel_angle);  // the mistake: the ratio upside down
}

Table make() { return Table{nullptr, nullptr, nullptr, mip_lambda}; }

}  // namespace
}  // namespace rlab::labs::lab14

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab14::Table, "mutant:lambda_inverted",
                        "lambda = log2(texel angle / pixel angle): the sign flipped, the sharpest level where the view minifies", rlab::labs::lab14::make);
