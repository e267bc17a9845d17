// The implementations of a lab's functions, chosen at run time by name, so that the app, the
// CLI and the grader switch between them without rebuilding:
//   "reference"      the course's solution
//   "student"        the student's file (labs/NN-name/student.cpp)
//   "mutant:NAME"    a classic wrong version (labs/NN-name/mutants/NAME.cpp), which must
//                    lose points with a message that names its mistake
// Each implementation file registers a table of function pointers (the lab's table type from
// core/rlab/lab/) with RLAB_LAB_IMPLEMENTATION; a null entry means "the reference's", so a
// student file lists only the functions of its own lab, and every other lab's function is the
// reference (one lab's bug never costs points in another).
#pragma once

#include <rlab/base/expected.h>

#include <string>
#include <vector>

namespace rlab::labs {

template <class Table>
struct Implementation {
  std::string name;     // "reference", "student", "mutant:NAME"
  std::string mistake;  // for a mutant: the classic error it makes, in one line
  Table (*make)();      // the table; null entries are filled from the reference
};

// Every implementation registered for the table type `Table`, in registration order.
template <class Table>
std::vector<Implementation<Table>>& implementations() {
  static std::vector<Implementation<Table>> registry;  // filled at static initialisation
  return registry;
}

template <class Table>
const Implementation<Table>* find_implementation(const std::string& name) {
  for (const Implementation<Table>& impl : implementations<Table>())
    if (impl.name == name) return &impl;
  return nullptr;
}

struct ImplementationInfo {
  std::string name;     // "reference", "student", "mutant:NAME"
  std::string mistake;  // mutants only
};

// Every implementation of the table type, by name and mistake (for listings).
template <class Table>
std::vector<ImplementationInfo> implementation_infos() {
  std::vector<ImplementationInfo> out;
  for (const Implementation<Table>& impl : implementations<Table>()) out.push_back({impl.name, impl.mistake});
  return out;
}

// The table of the implementation `name` of lab `lab_id`, each null entry taken from the
// reference's by `fill_nulls` (the lab's list of its entries); an error naming the lab and the
// implementation when either is not registered.
template <class Table>
Expected<Table> resolve_table(const char* lab_id, const std::string& name,
                              void (*fill_nulls)(Table& table, const Table& reference)) {
  const Implementation<Table>* impl = find_implementation<Table>(name);
  const Implementation<Table>* reference = find_implementation<Table>("reference");
  if (!impl)
    return make_error(std::string("lab ") + lab_id + ": no implementation '" + name +
                      "' (renderlab-grade lab-test --impls lists them)");
  if (!reference) return make_error(std::string("lab ") + lab_id + ": the reference implementation is not linked in");
  Table table = impl->make();
  fill_nulls(table, reference->make());
  return table;
}

template <class Table>
struct RegisterImplementation {
  RegisterImplementation(const char* name, const char* mistake, Table (*make)()) {
    implementations<Table>().push_back({name, mistake, make});
  }
};

}  // namespace rlab::labs

#define RLAB_LAB_CONCAT_(a, b) a##b
#define RLAB_LAB_CONCAT(a, b) RLAB_LAB_CONCAT_(a, b)
// RLAB_LAB_IMPLEMENTATION(lab::RaycastLab, "student", "", make_table): registers make_table().
#define RLAB_LAB_IMPLEMENTATION(Table, name, mistake, make)                                  \
  static const ::rlab::labs::RegisterImplementation<Table> RLAB_LAB_CONCAT(rlab_lab_impl_,  \
                                                                           __LINE__)(name, mistake, make)
