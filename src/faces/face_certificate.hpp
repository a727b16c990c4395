#pragma once
// The certificate of regions on faces (docs/theory.md, "Regions on faces"):
// a contact at a vertex inside a face is a contact on either edge there, so
// the regions are independent iff every combination of their closed
// per-edge pieces (one piece per finger) is an independent box of its edge
// problem, each decided by its two corner grasps; the LP certificate gives a
// second, independent opinion on each. The constraints and the quality
// threshold are checked on every combination too.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "closure/closure_model.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "model/face.hpp"

namespace fcregions {

// corners: the two-corner certificate of every combination (what the growth
// asks); full: the LP certificate of each as well, and the worst quality
// (what a result gets).
enum class FaceCheckLevel { corners, full };

struct FaceCheck {
  bool independent = false;      // every combination passes
  std::size_t combinations = 0;  // combinations checked
  bool critical = false;         // some combination's closed box touches critical grasps
  // The first combination that fails, its grasp that is not FC (or below
  // the threshold) in the pieces' edge coordinates when one is known, and
  // why; `failure` names the test as `check --json` does:
  // outside_constraints, not_independent or below_quality.
  std::vector<FacePiece> combination;
  std::vector<double> grasp;
  std::string failure;
  std::string reason;
  std::optional<BoxQuality> below;  // below_quality: the failing combination's worst grasp
  // The worst quality over the combinations (full level, when independent),
  // its grasp in the faces' arc length.
  std::optional<BoxQuality> quality;
};

// Checks regions of one problem on faces, again and again (the growth asks
// it at every step): each combination's edge problem and closure model are
// built once, and the combination that failed last is tried first.
class FaceCertifier {
 public:
  FaceCertifier(const Problem& problem, double min_quality);

  // The regions `box` (one arc-length interval of its face per finger):
  // each within its face and reach, and every combination of their pieces
  // as above, against the quality threshold (0: force closure only).
  FaceCheck check(const std::vector<Interval>& box, FaceCheckLevel level);

 private:
  struct Entry {
    Problem problem;
    ClosureModel closure;
  };
  const Entry* entry(const std::vector<std::size_t>& choice);

  const Problem& problem_;
  double min_quality_;
  std::vector<Face> faces_;
  std::map<std::vector<std::size_t>, std::optional<Entry>> entries_;
  std::vector<std::size_t> last_failed_;  // indices into the faces' edges, per finger
};

// One check, without the cache.
FaceCheck check_face_regions(const Problem& problem, const std::vector<Interval>& box, FaceCheckLevel level,
                             double min_quality);

}  // namespace fcregions
