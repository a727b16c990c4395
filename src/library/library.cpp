#include "fcregions/library.hpp"

#include <glpk.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>

#include "fcregions/closure.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/solve.hpp"
#include "model/face.hpp"
#include "model/smooth_faces.hpp"

namespace fcregions {

std::uint64_t assignment_count(std::size_t edge_count, std::size_t fingers) {
  // C(n + N - 1, N) = prod_{k=1..N} (n - 1 + k) / k; every partial product
  // is itself a binomial coefficient, so the division is exact.
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  if (edge_count == 0) return fingers == 0 ? 1 : 0;
  std::uint64_t c = 1;
  for (std::uint64_t k = 1; k <= fingers; ++k) {
    const std::uint64_t factor = edge_count - 1 + k;
    if (c > kMax / factor) return kMax;
    c = c * factor / k;
  }
  return c;
}

std::vector<Assignment> edge_assignments(std::size_t edge_count, std::size_t fingers) {
  std::vector<Assignment> all;
  if (edge_count == 0) return all;
  Assignment a(fingers, 0);
  while (true) {
    all.push_back(a);
    // The next non-decreasing list: raise the last entry that can rise and
    // level everything after it with it.
    std::size_t i = fingers;
    while (i > 0 && a[i - 1] == edge_count - 1) --i;
    if (i == 0) return all;
    const std::size_t raised = a[i - 1] + 1;
    std::fill(a.begin() + static_cast<std::ptrdiff_t>(i - 1), a.end(), raised);
  }
}

std::uint64_t assignment_index(const Assignment& edges, std::size_t edge_count) {
  // Those before `edges` are, for each position i, the lists that agree
  // with it before i and hold there a value v from edges[i-1] (0 at i = 0)
  // up to edges[i] - 1, followed by any non-decreasing tail of m = N-i-1
  // values in [v, n): C(n - v + m - 1, m) of them. Summed over v, the
  // hockey-stick identity leaves assignment_count(n - low, m + 1) -
  // assignment_count(n - edges[i], m + 1).
  const std::size_t fingers = edges.size();
  std::uint64_t index = 0;
  std::size_t low = 0;
  for (std::size_t i = 0; i < fingers; ++i) {
    index += assignment_count(edge_count - low, fingers - i) - assignment_count(edge_count - edges[i], fingers - i);
    low = edges[i];
  }
  return index;
}

Assignment assignment_at(std::uint64_t index, std::size_t edge_count, std::size_t fingers) {
  // Precondition: index < assignment_count(edge_count, fingers).
  Assignment edges(fingers, 0);
  std::size_t v = 0;
  for (std::size_t i = 0; i < fingers; ++i) {
    // Skip the values at position i whose tails all come before `index`.
    for (std::uint64_t tails; index >= (tails = assignment_count(edge_count - v, fingers - i - 1)); ++v)
      index -= tails;
    edges[i] = v;
  }
  return edges;
}

std::optional<Details> details_from_string(const std::string& text) {
  for (Details d : {Details::full, Details::summary, Details::none})
    if (text == to_string(d)) return d;
  return std::nullopt;
}

std::string to_string(Details details) {
  switch (details) {
    case Details::full:
      return "full";
    case Details::summary:
      return "summary";
    case Details::none:
      return "none";
  }
  return "full";
}

std::optional<Shard> shard_from_string(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  auto number = [](const std::string& s) -> std::optional<std::size_t> {
    if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    return std::stoul(s);
  };
  const auto i = number(text.substr(0, slash)), k = number(text.substr(slash + 1));
  if (!i || !k || *i < 1 || *i > *k) return std::nullopt;
  return Shard{*i - 1, *k};
}

std::string to_string(const Shard& shard) {
  return std::to_string(shard.index + 1) + "/" + std::to_string(shard.count);
}

std::vector<Assignment> shard_of(const std::vector<Assignment>& all, const Shard& shard) {
  std::vector<Assignment> mine;
  for (std::size_t a = shard.index; a < all.size(); a += shard.count) mine.push_back(all[a]);
  return mine;
}

Problem assignment_problem(const Problem& object, const Assignment& edges, std::optional<double> friction,
                           const std::vector<Finger>& faces) {
  Problem p = object;
  p.fingers.clear();
  for (std::size_t e : edges)
    p.fingers.push_back(faces.empty() ? Finger{e, std::nullopt, std::nullopt, std::nullopt, std::nullopt} : faces[e]);
  if (friction) p.friction = *friction;
  return p;
}

std::vector<Finger> library_faces(const Polygon& polygon, double max_turn_degrees) {
  std::vector<Finger> faces;
  const double degree = std::acos(-1.0) / 180;  // as `fcregions faces` turns degrees into radians, to the bit
  for (const FaceSpan& span : smooth_faces(polygon, max_turn_degrees * degree)) {
    Finger f{span.first, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
    if (span.last != span.first) f.face_last = span.last;
    faces.push_back(f);
  }
  return faces;
}

std::size_t place_count(const Problem& object, const LibraryOptions& options) {
  return options.faces.empty() ? object.polygon.size() : options.faces.size();
}

namespace {

// The problem whose forces are every force of `problem`'s fingers anywhere
// on their faces: a finger on each edge of each face. When its forces cannot
// positively span the plane, no grasp of `problem` has forces that can.
Problem every_edge_of_the_faces(const Problem& problem) {
  if (!problem.has_faces()) return problem;
  Problem every = problem;
  every.fingers.clear();
  for (std::size_t i = 0; i < problem.fingers.size(); ++i)
    for (std::size_t e : face_of(problem.polygon, problem.fingers[i]).edges)
      every.fingers.push_back(Finger{e, std::nullopt, std::nullopt, problem.fingers[i].friction, std::nullopt});
  return every;
}

}  // namespace

LibraryEntry solve_assignment(const Problem& object, const Assignment& edges, const LibraryOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const Problem problem = assignment_problem(object, edges, options.friction, options.faces);
  LibraryEntry entry{edges, problem.friction, false, {}, {}, std::nullopt};
  if (!options.faces.empty()) {
    entry.faces = problem.fingers;
    entry.max_turn = options.max_turn;
  }
  if (forces_span_plane(build_grasp_model(every_edge_of_the_faces(problem))) != Closure::fc) {
    entry.pruned = true;
    entry.result.problem = problem.name;
    entry.result.method = to_string(options.method);
    entry.result.reason = problem.has_faces()  // a face of one edge is an edge
                              ? "pruned: the finger forces on these faces cannot positively span the plane"
                              : "pruned: the finger forces on these edges cannot positively span the plane";
    entry.result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return entry;
  }
  entry.result = solve(problem, options.method);  // refused when too large for the method
  return entry;
}

void solve_each(const Problem& object, std::size_t count, const std::function<Assignment(std::size_t)>& assignment,
                const LibraryOptions& options, const std::function<void(std::size_t, LibraryEntry&&)>& on_done) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // guards failure
  std::exception_ptr failure;
  auto work = [&] {
    for (std::size_t k = next++; k < count; k = next++) {
      try {
        on_done(k, solve_assignment(object, assignment(k), options));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  const bool glpk_reentrant = glp_config("TLS") != nullptr;
  unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (!glpk_reentrant) jobs = 1;
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, count));
  if (jobs <= 1) {
    work();
  } else {
    std::vector<std::thread> workers;
    for (unsigned w = 0; w < jobs; ++w)
      workers.emplace_back([&] {
        work();
        glp_free_env();  // this thread's GLPK environment (thread-local)
      });
    for (std::thread& t : workers) t.join();
  }
  if (failure) std::rethrow_exception(failure);
}

std::vector<LibraryEntry> solve_library(const Problem& object, const std::vector<Assignment>& assignments,
                                        const LibraryOptions& options,
                                        const std::function<void(const LibraryEntry&)>& on_done) {
  std::vector<LibraryEntry> entries(assignments.size());
  std::mutex mutex;  // on_done's calls never overlap
  solve_each(
      object, assignments.size(), [&](std::size_t k) { return assignments[k]; }, options,
      [&](std::size_t k, LibraryEntry&& entry) {
        entries[k] = std::move(entry);  // each k once: no two workers write one element
        if (!on_done) return;
        const std::lock_guard<std::mutex> lock(mutex);
        on_done(entries[k]);
      });
  std::sort(entries.begin(), entries.end(), [](const LibraryEntry& a, const LibraryEntry& b) {
    return ranks_before(rank_key(a), rank_key(b));
  });
  return entries;
}

RankKey rank_key(const LibraryEntry& entry) {
  return {entry.result.status == Status::found && entry.result.certified, entry.result.min_length(), entry.edges};
}

bool ranks_before(const RankKey& a, const RankKey& b) {
  if (a.found != b.found) return a.found;
  if (a.min_length != b.min_length) return a.min_length > b.min_length;
  return a.edges < b.edges;
}

}  // namespace fcregions
