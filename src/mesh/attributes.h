#pragma once
// Typed per-element data that grows with the mesh and follows garbage_collection().
//
// Example: VertexData<double> curvature(mesh, 0.0);  curvature[v] = 1.5;

#include <cstddef>
#include <memory>
#include <vector>

#include "mesh/handles.h"

namespace dgp {
namespace detail {

class AttributeArrayBase {
 public:
  virtual ~AttributeArrayBase() = default;
  virtual void resize(std::size_t n) = 0;
  // Keeps entry i at old_to_new[i] (kNoIndex drops it); the result has n entries.
  virtual void compact(const std::vector<Index>& old_to_new, std::size_t n) = 0;
};

// One cell per element; the wrapper keeps std::vector<bool> from being used.
template <class T>
struct Cell {
  T value;
};

template <class T>
class AttributeArray final : public AttributeArrayBase {
 public:
  AttributeArray(std::size_t n, const T& init) : init_(init), cells_(n, Cell<T>{init}) {}
  void resize(std::size_t n) override { cells_.resize(n, Cell<T>{init_}); }
  void compact(const std::vector<Index>& old_to_new, std::size_t n) override {
    std::vector<Cell<T>> kept(n, Cell<T>{init_});
    for (std::size_t i = 0; i < old_to_new.size() && i < cells_.size(); ++i)
      if (old_to_new[i] != kNoIndex) kept[old_to_new[i]] = std::move(cells_[i]);
    cells_ = std::move(kept);
  }
  T& at(Index i) { return cells_.at(i).value; }
  const T& at(Index i) const { return cells_.at(i).value; }
  std::size_t size() const { return cells_.size(); }

 private:
  T init_;
  std::vector<Cell<T>> cells_;
};

// The live attribute arrays of one element kind. Arrays die with their MeshData handle.
class AttributeRegistry {
 public:
  AttributeRegistry() = default;
  AttributeRegistry(const AttributeRegistry&) {}  // a copied mesh starts without attributes
  AttributeRegistry& operator=(const AttributeRegistry&) { return *this; }
  AttributeRegistry(AttributeRegistry&&) noexcept = default;
  AttributeRegistry& operator=(AttributeRegistry&&) noexcept = default;

  void add(const std::shared_ptr<AttributeArrayBase>& array) { arrays_.push_back(array); }
  // Inline empty check: allocation calls this for every new element, and most meshes
  // carry no attributes.
  void resize_all(std::size_t n) {
    if (!arrays_.empty()) resize_live(n);
  }
  void compact_all(const std::vector<Index>& old_to_new, std::size_t n);

 private:
  void resize_live(std::size_t n);
  std::vector<std::weak_ptr<AttributeArrayBase>> arrays_;
};

}  // namespace detail

template <class H, class T>
class MeshData {
 public:
  MeshData() = default;
  explicit MeshData(Mesh& mesh, const T& init = T{});
  MeshData(const MeshData& other);  // deep copy, registered with the same mesh
  MeshData& operator=(const MeshData& other);
  MeshData(MeshData&&) noexcept = default;
  MeshData& operator=(MeshData&&) noexcept = default;

  T& operator[](H h) { return data_->at(h.index()); }
  const T& operator[](H h) const { return data_->at(h.index()); }
  T& operator[](Index i) { return data_->at(i); }
  const T& operator[](Index i) const { return data_->at(i); }
  std::size_t size() const { return data_ ? data_->size() : 0; }

 private:
  Mesh* mesh_ = nullptr;
  std::shared_ptr<detail::AttributeArray<T>> data_;
};

template <class T>
using VertexData = MeshData<Vertex, T>;
template <class T>
using HalfedgeData = MeshData<Halfedge, T>;
template <class T>
using EdgeData = MeshData<Edge, T>;
template <class T>
using FaceData = MeshData<Face, T>;

}  // namespace dgp
