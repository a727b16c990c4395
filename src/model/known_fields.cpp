#include "model/known_fields.hpp"

#include <algorithm>

#include "base/nearest_name.hpp"
#include "fcregions/error.hpp"

namespace fcregions {

std::string field_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

void check_known_fields(const nlohmann::json& object, const std::string& path, const std::vector<std::string>& known,
                        const std::vector<std::string>& more) {
  if (!object.is_object()) return;
  auto among = [](const std::vector<std::string>& names, const std::string& key) {
    return std::find(names.begin(), names.end(), key) != names.end();
  };
  for (auto it = object.begin(); it != object.end(); ++it)
    if (!among(known, it.key()) && !among(more, it.key())) {
      std::vector<std::string> names = known;
      names.insert(names.end(), more.begin(), more.end());
      throw InputError(field_path(path, it.key()), unknown_name_message(it.key(), names));
    }
}

}  // namespace fcregions
