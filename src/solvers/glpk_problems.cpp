#include "solvers/glpk_problems.hpp"

namespace fcregions::glpk {
namespace {

// The kept problem: a plain pointer, readable until its thread ends.
thread_local glp_prob* kept = nullptr;

// Deletes the kept problem when its thread exits: GLPK never frees an
// environment by itself, so it is still there unless free_environment()
// ran, which forgot the problem first.
struct DeleteAtExit {
  DeleteAtExit() = default;
  DeleteAtExit(const DeleteAtExit&) = delete;
  DeleteAtExit& operator=(const DeleteAtExit&) = delete;
  ~DeleteAtExit() {
    if (kept) glp_delete_prob(kept);
    kept = nullptr;
  }
};

}  // namespace

glp_prob* kept_problem(int rows, int cols) {
  thread_local const DeleteAtExit guard;  // made with the thread's first problem
  if (!kept) kept = glp_create_prob();
  if (glp_get_num_rows(kept) != rows || glp_get_num_cols(kept) != cols) {
    glp_erase_prob(kept);
    glp_add_rows(kept, rows);
    glp_add_cols(kept, cols);
  }
  return kept;
}

void free_environment() {
  if (kept) glp_delete_prob(kept);
  kept = nullptr;
  glp_free_env();
}

}  // namespace fcregions::glpk
