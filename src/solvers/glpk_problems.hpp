#pragma once
// The GLPK problem a thread keeps for the certificate's LPs, and the end of
// the thread's GLPK environment. A problem made afresh for each LP cost
// 1.7 of the 4.4 us an LP of 8 primitive wrenches took (making and freeing
// the problem and its factorisation's memory; 2.7 us reused, 25 against 23
// at 128 wrenches), and the certificate runs two LPs on every box it
// certifies. GLPK's environment is thread-local and holds every problem
// the thread made, so a thread that frees it frees the kept problem through
// free_environment(), which forgets it first.

#include <glpk.h>

namespace fcregions::glpk {

// The thread's kept problem with `rows` rows and `cols` columns (made, or
// erased and remade when its shape differs). Everything else is as its
// last user left it: a user sets every bound, coefficient, objective and
// status it reads, and unscales what it scaled.
glp_prob* kept_problem(int rows, int cols);

// glp_free_env() for this thread, the kept problem forgotten first. Every
// glp_free_env() of the library goes through here.
void free_environment();

}  // namespace fcregions::glpk
