// LAB05 mutant 'lambda_ln': lambda = ln(rho) (std::log) instead of log2(rho): the mip level grows too slowly, too sharp far away
#include "../lab05.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab05 {
namespace {

float mip_lambda(Vec2 duv_dx, Vec2 duv_dy, int width, int height) {
  const Vec2 size{float(width), float(height)};
  const float rho = std::max(glm::length(duv_dx * size), glm::length(duv_dy * size));
  return std::log(rho);  // the mistake: the natural logarithm
}

Table make() { return Table{nullptr, nullptr, mip_lambda, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab05

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab05::Table, "mutant:lambda_ln",
                        "lambda = ln(rho) (std::log) instead of log2(rho): the mip level grows too slowly, too sharp far away", rlab::labs::lab05::make);
