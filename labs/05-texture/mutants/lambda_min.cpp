// LAB05 mutant 'lambda_min': lambda from the shorter footprint vector (min) instead of the longer (max): a mip level too sharp, which aliases
#include "../lab05.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab05 {
namespace {

float mip_lambda(Vec2 duv_dx, Vec2 duv_dy, int width, int height) {
  const Vec2 size{float(width), float(height)};
  const float rho = std::min(glm::length(duv_dx * size), glm::length(duv_dy * size));  // the mistake: min
  return std::log2(rho);
}

Table make() { return Table{nullptr, nullptr, mip_lambda, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "mutant:lambda_min",
                        "lambda from the shorter footprint vector (min) instead of the longer (max): a mip level too sharp, which aliases", rlab::labs::lab05::make);
