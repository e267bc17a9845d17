// LAB11 mutant 'one_endpoint_cost': the cost from one endpoint quadric only, v^T Q1 v / w1: the planes around the other end are forgotten, so an edge into a sharp feature looks cheap
#include "../lab11.h"

#include <algorithm>
#include <cmath>

namespace rlab::labs::lab11 {
namespace {

double collapse_cost(const Quadric& q1, const Quadric&, const glm::dvec3& x) { return simp::quadric_mean_error(q1, x); }

Table make() { return Table{nullptr, collapse_cost, nullptr, nullptr}; }

}  // namespace
}  // namespace rlab::labs::lab11

RLAB_LAB_IMPLEMENTATION(rlab::labs::lab11::Table, "mutant:one_endpoint_cost",
                        "the cost from one endpoint quadric only, v^T Q1 v / w1: the planes around the other end are forgotten, so an edge into a sharp feature looks cheap", rlab::labs::lab11::make);
