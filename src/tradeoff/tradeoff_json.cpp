// The trade-off curve as a tradeoff file (docs/formats.md "Trade-off files").

#include <nlohmann/json.hpp>

#include "io/result_json.hpp"
#include "fcregions/tradeoff.hpp"

namespace fcregions {

using nlohmann::json;

namespace {

json binding_json(const Binding& b) {
  json facets = json::array();
  for (const CornerFacet& f : b.facets)
    facets.push_back({{"corner", f.corner},
                      {"value", f.value},
                      {"facets", f.facets},
                      {"binds", f.binds}});
  return {{"label", b.label}, {"facets", facets}, {"sets", b.sets}};
}

}  // namespace

std::optional<std::string> tradeoff_text(const Tradeoff& curve, const Problem& problem) {
  json points = json::array(), knees = json::array();
  for (std::size_t k = 0; k < curve.points.size(); ++k) {
    const TradeoffPoint& p = curve.points[k];
    if (p.result.failed_certificate()) return std::nullopt;
    json j = {{"q", p.q}, {"status", to_string(p.result.status)}};
    if (p.lower) j["lower"] = *p.lower;
    if (p.upper) {
      j["upper"] = *p.upper;
      j["upper_is"] = p.upper_is;
    }
    j["lower_envelope"] = p.lower_envelope;
    if (p.lower_from) j["lower_from"] = *p.lower_from;
    if (p.upper_envelope) j["upper_envelope"] = *p.upper_envelope;
    if (p.binds) j["binds"] = binding_json(*p.binds);
    j["knee"] = p.knee;
    j["result"] = to_json(p.result, problem);
    if (p.knee) knees.push_back({{"point", k}, {"q", p.q}, {"label", p.binds->label}});
    points.push_back(std::move(j));
  }
  const json q_max = {{"epsilon", curve.q_max.epsilon},
                      {"grasp", curve.q_max.grasp},
                      {"is", "best_found"},
                      {"sampled", curve.q_max.sampled},
                      {"searches", curve.q_max.searches},
                      {"probes", curve.q_max.probes},
                      {"upper", curve.q_max.upper}};
  const json j = {{"problem", curve.problem}, {"method", curve.method}, {"q_max", q_max},
                  {"points", points},         {"knees", knees}};
  return j.dump(2) + "\n";
}

}  // namespace fcregions
