#pragma once
// FCREGIONS_FMA_CLONES before a function's definition makes two copies of
// it, one for processors with FMA and one for the rest, and lets the
// dynamic loader pick one at start (GCC's target_clones, on x86-64 ELF).
// The library is built for the baseline x86-64, which has no FMA
// instruction, so every std::fma (accurate_cross: two a call) is a call
// into libm; in the FMA copy it is one instruction. Both give the same
// numbers: fma rounds once whichever way it is done, and no other
// expression is fused, since the project compiles with -ffp-contract=off
// (CMakeLists.txt). Measured on the hot loops that make dependent sets
// (bench/RESULTS.md, issue 32's tenth pass).

// GCC only: Clang 14 (the sanitizer and fuzzer builds) makes a member
// function so cloned a symbol that other translation units' calls do not
// find (the link of SetCursor::next failed), and those builds are not the
// ones timed.
#if defined(__x86_64__) && defined(__ELF__) && !defined(__FMA__) && defined(__GNUC__) && !defined(__clang__)
#define FCREGIONS_FMA_CLONES __attribute__((target_clones("fma", "default")))
#else
#define FCREGIONS_FMA_CLONES
#endif
