#pragma once
// The library's exception family. Every message starts with the function's name:
// "Mesh::garbage_collection: ...".

#include <stdexcept>
#include <string>

namespace dgp {

// Base of everything the library throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A handle that is null, out of range, erased or from another mesh (checked builds).
class InvalidHandle : public Error {
 public:
  using Error::Error;
};

// A broken precondition of a function: bad arguments, a mesh of the wrong kind.
class InvalidInput : public Error {
 public:
  using Error::Error;
};

// A write to a mesh frozen by a FreezeGuard (checked builds): "Vertex::set_position on a
// frozen mesh". Not an InvalidInput: the caller's arguments were fine, its code was not.
class FrozenMesh : public Error {
 public:
  using Error::Error;
};

// Connectivity that cannot be built or does not hold.
class TopologyError : public Error {
 public:
  using Error::Error;
};

// A file that cannot be read or written. where() names the file and line or element.
class IOError : public Error {
 public:
  IOError(const std::string& file, const std::string& where, const std::string& what)
      : Error(file + (where.empty() ? "" : ":" + where) + ": " + what),
        file_(file),
        where_(where) {}
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }

 private:
  std::string file_;
  std::string where_;
};

}  // namespace dgp
