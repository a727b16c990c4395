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

// Each class's destructor is defined in src/base/error.cpp: its key
// function, so that its type information is emitted there once.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~Error() override;
};

class InputError : public Error {
 public:
  // what() is "field: message", or the message alone for an empty field.
  InputError(std::string field, const std::string& message);
  ~InputError() override;
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

class OutputError : public Error {
 public:
  using Error::Error;
  ~OutputError() override;
};

class InternalError : public Error {
 public:
  using Error::Error;
  ~InternalError() override;
};

}  // namespace fcregions
