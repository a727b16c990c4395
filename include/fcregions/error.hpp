#pragma once
// The exceptions of the library: everything it throws derives from Error.
//
//  InputError     bad input (a file, a problem built in code, an argument);
//                 `field` is the JSON path of the offending value
//                 ("fingers[2].edge"), empty for a file that is not JSON.
//  OutputError    a file that cannot be written (a figure).
//  InternalError  a solver that proved nothing where an answer is owed, or a
//                 broken invariant: a bug, to be reported with the input.

#include <stdexcept>
#include <string>

namespace fcregions {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputError : public Error {
 public:
  InputError(std::string field, const std::string& message)
      : Error(field.empty() ? message : field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

class OutputError : public Error {
 public:
  using Error::Error;
};

class InternalError : public Error {
 public:
  using Error::Error;
};

}  // namespace fcregions
