#pragma once
// A grasp library: every way of putting N interchangeable fingers on the
// edges of one object, each solved (formats and resume
// semantics: docs/library.md).
//
// Fingers are interchangeable, so an assignment is a multiset of N edges,
// written as its sorted edge list; several fingers may share an edge. There
// are C(n + N - 1, N) of them on an n-gon. They are enumerated in
// lexicographic order of the sorted lists; assignment number a (0-based, in
// that order) belongs to shard a mod K, so K shards cover them all, each once.
//
// Assignments whose force directions cannot positively span the plane admit
// no FC grasp anywhere on their edges (docs/theory.md Lemma 1: part (i) does not
// depend on the positions); they are pruned before any solving and reported
// as `status: none`.
//
// With faces (`library --faces DEG`, docs/library.md "Faces") the places are
// the faces of `fcregions faces --max-turn DEG` instead of the edges, in
// order of their first edge: an assignment is a multiset of N faces, written
// as its sorted list of face numbers, and everything above holds with faces
// for edges (a face of one edge is that edge, solved as one).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

// Sorted (non-decreasing) edge indices, one per finger.
using Assignment = std::vector<std::size_t>;

// C(edge_count + fingers - 1, fingers), saturated at UINT64_MAX.
std::uint64_t assignment_count(std::size_t edge_count, std::size_t fingers);

// Every assignment of `fingers` fingers to `edge_count` edges, in
// lexicographic order.
std::vector<Assignment> edge_assignments(std::size_t edge_count, std::size_t fingers);

// The position of `edges` (sorted, every entry < edge_count) in that order,
// and its inverse: assignment_at(assignment_index(a, n), n, a.size()) == a.
// Both take O(fingers^2) or O(fingers * edge_count) steps and no memory, so
// a large library need not enumerate its assignments.
std::uint64_t assignment_index(const Assignment& edges, std::size_t edge_count);
Assignment assignment_at(std::uint64_t index, std::size_t edge_count, std::size_t fingers);

// Slice `index` (0-based) of `count`.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};
// "I/K" with 1 <= I <= K, as the command line writes it (I is 1-based).
std::optional<Shard> shard_from_string(const std::string& text);
std::string to_string(const Shard& shard);

// The assignments of `shard`, in their original order.
std::vector<Assignment> shard_of(const std::vector<Assignment>& all, const Shard& shard);

// An object file: a problem file whose `fingers` are ignored (and may be
// absent). Throws InputError naming the field for anything else that is bad.
Problem load_object(const std::string& path);

// The object with one plain finger (no reach, no workspace) on each edge of
// `edges`, in that order; `friction` replaces the object's friction when set.
// With `faces` (library_faces), `edges` are face numbers: finger i is
// faces[edges[i]].
Problem assignment_problem(const Problem& object, const Assignment& edges, std::optional<double> friction,
                           const std::vector<Finger>& faces = {});

// The faces of `fcregions faces --max-turn max_turn_degrees` (every edge on
// one of them), in order of their first edge, each as a plain finger on it
// (Finger::edge its first edge, face_last its last; none for a face of one edge).
std::vector<Finger> library_faces(const Polygon& polygon, double max_turn_degrees);

struct LibraryOptions {
  Method method = Method::global;
  std::optional<double> friction;  // overrides the object's
  unsigned jobs = 0;               // worker threads; 0: one per core
  // library --faces DEG: the places fingers are assigned to are these
  // faces (library_faces(polygon, DEG)) instead of the edges; empty: the edges.
  std::vector<Finger> faces;
  std::optional<double> max_turn;  // the DEG they were found with, recorded in every line
};

// The places an assignment takes fingers from: the object's edges, or the faces.
std::size_t place_count(const Problem& object, const LibraryOptions& options);

// How much of each method's details a library line keeps (docs/formats.md,
// "Library files"): all of them; only the counters (every detail that is a
// number, string or boolean, or an object of those); or none.
enum class Details { full, summary, none };
std::optional<Details> details_from_string(const std::string& text);
std::string to_string(Details details);

struct LibraryEntry {
  Assignment edges;       // edge numbers, or (with faces) face numbers
  double friction = 0.0;  // the mu every finger had
  bool pruned = false;    // forces cannot span the plane: not solved
  Result result;
  // With faces: each finger (on its face, as LibraryOptions::faces has it)
  // and the run's DEG; empty and none on edges.
  std::vector<Finger> faces;
  std::optional<double> max_turn;
};

// Prunes or solves one assignment. One that the method refuses as too large
// (pipeline/size_limits.hpp) has status `refused`, as solve() returns it.
LibraryEntry solve_assignment(const Problem& object, const Assignment& edges, const LibraryOptions& options);

// Solves every assignment with `options.jobs` threads and returns the
// entries ranked (see `ranks_before`). Each entry is handed to `on_done` as
// it completes, one at a time (calls never overlap), in completion order.
// The result does not depend on the number of threads, except `seconds`.
//
// Threads: GLPK keeps its environment in thread-local storage when built
// with it (Debian's is: glp_config("TLS") names the specifier), so
// independent problems may be solved in parallel; each worker frees its
// environment before it ends. Without TLS the work runs on one thread.
std::vector<LibraryEntry> solve_library(const Problem& object, const std::vector<Assignment>& assignments,
                                        const LibraryOptions& options,
                                        const std::function<void(const LibraryEntry&)>& on_done = {});

// The streaming form that solve_library is built on, for libraries too
// large to hold: solves assignment(k) for every k < count, in that order of
// starting, and hands each entry with its k to `on_done` on the worker that
// solved it, in completion order; nothing is kept. Calls of `on_done` may
// overlap (one per worker): what it shares, it serialises itself, so that
// the work of turning an entry into output runs on every worker at once.
// `assignment` may be called from any worker thread, one call at a time
// per k.
void solve_each(const Problem& object, std::size_t count, const std::function<Assignment(std::size_t)>& assignment,
                const LibraryOptions& options, const std::function<void(std::size_t, LibraryEntry&&)>& on_done);

// One line of the library file (JSON Lines, without the newline): the result
// file's JSON, plus "edges" (with faces: "assigned_faces", each finger's face
// [first, last], and "max_turn"), "friction" and "pruned", with the method's
// details as `details` says (and, unless full, "details" naming the level,
// so a file says what it holds; the quality then keeps only its epsilon and
// torque_scale), and "min_quality" when the object's is above 0 (every
// assignment is solved with the object's min_quality). An entry whose regions failed their
// certificate (Result::failed_certificate) is a bug's output: it is never
// written, and its line is nothing.
std::optional<std::string> library_line_text(const LibraryEntry& entry, const Problem& object,
                                             Details details = Details::full);

// What a library file is ranked by: entries with certified regions first,
// then larger min_length, then the edge list (unique, so the order is total;
// with faces the face numbers, or in a line their first edges: the same order).
struct RankKey {
  bool found = false;
  double min_length = 0.0;
  Assignment edges;
};
RankKey rank_key(const LibraryEntry& entry);
bool ranks_before(const RankKey& a, const RankKey& b);

}  // namespace fcregions
