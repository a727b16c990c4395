#include "fcregions/error.hpp"

#include <utility>

namespace fcregions {

Error::~Error() = default;

InputError::InputError(std::string field, const std::string& message)
    : Error(field.empty() ? message : field + ": " + message), field_(std::move(field)) {}
InputError::~InputError() = default;

OutputError::~OutputError() = default;

InternalError::~InternalError() = default;

}  // namespace fcregions
