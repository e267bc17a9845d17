// LAB11 mutant 'missing_d_terms': p p^T summed without the d terms (b = d n and c = d^2 left at 0): the quadric measures the distance to the parallel plane through the origin
#include "../lab11.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab11 {
namespace {

Quadric triangle_quadric(Vec3 p0, Vec3 p1, Vec3 p2) {
  Quadric q = lab::reference_triangle_quadric(p0, p1, p2);
  q.b0 = q.b1 = q.b2 = q.c = 0;  // the mistake: only n n^T
  return q;
}

Table make() { return Table{triangle_quadric, nullptr, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "mutant:missing_d_terms",
                        "p p^T summed without the d terms (b = d n and c = d^2 left at 0): the quadric measures the distance to the parallel plane through the origin", rlab::labs::lab11::make);
