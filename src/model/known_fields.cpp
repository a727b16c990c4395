#include "model/known_fields.hpp"

#include <algorithm>

#include "base/nearest_name.hpp"
#include "fcregions/error.hpp"

namespace fcregions {

std::string field_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

void check_known_fields(const nlohmann::json& object, const std::string& path, const std::vector<std::string>& known) {
  if (!object.is_object()) return;
  for (auto it = object.begin(); it != object.end(); ++it)
    if (std::find(known.begin(), known.end(), it.key()) == known.end())
      throw InputError(field_path(path, it.key()), unknown_name_message(it.key(), known));
}

}  // namespace fcregions
