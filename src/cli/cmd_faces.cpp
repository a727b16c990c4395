#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "read_input.hpp"
#include "fcregions/library.hpp"
#include "format.hpp"
#include "model/face.hpp"
#include "model/smooth_faces.hpp"

namespace fcregions::cli {

int run_faces(const std::string& problem_file, double max_turn_degrees, bool as_json) {
  // An object file will do: its fingers, if any, are not read.
  const Problem object = read_object(problem_file);
  const double degree = std::acos(-1.0) / 180;
  nlohmann::json list = nlohmann::json::array();
  for (const FaceSpan& span : smooth_faces(object.polygon, max_turn_degrees * degree)) {
    Finger f;
    f.edge = span.first;
    f.face_last = span.last;
    const Face face = face_of(object.polygon, f);
    double turned = 0.0;
    for (std::size_t k = 1; k < face.edges.size(); ++k) turned += turning_at(object.polygon, face.edges[k]);
    list.push_back({{"face", {span.first, span.last}},
                    {"edges", face.edges.size()},
                    {"length", face.length},
                    {"turn", turned / degree}});
  }
  if (as_json) {
    std::cout << nlohmann::json{{"problem", object.name}, {"max_turn", max_turn_degrees}, {"faces", list}}.dump(2)
              << "\n";
    return 0;
  }
  std::cout << object.name << ": " << list.size() << " faces, turning at most " << format_number(max_turn_degrees)
            << " degrees at every inner vertex\n";
  for (const nlohmann::json& j : list)
    std::cout << "  face [" << j["face"][0].get<std::size_t>() << ", " << j["face"][1].get<std::size_t>() << "]  "
              << j["edges"].get<std::size_t>() << " edges  length " << format_number(j["length"].get<double>())
              << "  turns " << format_number(j["turn"].get<double>()) << " degrees\n";
  return 0;
}

}  // namespace fcregions::cli
