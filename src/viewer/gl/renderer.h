#pragma once
// Draws one mesh from its GeometryCache: GPU buffers that follow the cache incrementally
// (only the dirty ranges are uploaded), plus the per-frame highlights. Needs a current GL
// context for its whole life.

#include <cstddef>

#include <glm/mat4x4.hpp>

#include "viewer/core/display.h"
#include "viewer/core/geometry_cache.h"
#include "viewer/core/highlight.h"
#include "viewer/gl/gl.h"

namespace dgp::viewer::gl {

// One vertex array and its buffer; grows by doubling, re-uploaded whole only then.
class GpuArray {
 public:
  enum class Layout { Surface, Colored };  // SurfaceVertex, or Line/PointVertex
  explicit GpuArray(Layout layout);
  ~GpuArray();
  GpuArray(const GpuArray&) = delete;
  GpuArray& operator=(const GpuArray&) = delete;
  // Uploads the dirty ranges of `data` (everything when all or when it outgrew the buffer).
  void sync(const void* data, std::size_t count, std::size_t stride,
            const std::vector<Range>& dirty, bool all);
  void draw(GLenum mode) const;
  std::size_t uploaded_bytes() const { return uploaded_; }  // since construction

 private:
  GLuint vao_ = 0, vbo_ = 0;
  std::size_t capacity_ = 0, count_ = 0, uploaded_ = 0;
};

class MeshRenderer {
 public:
  MeshRenderer();
  ~MeshRenderer();
  MeshRenderer(const MeshRenderer&) = delete;
  MeshRenderer& operator=(const MeshRenderer&) = delete;

  // Uploads what changed in the cache since the last sync [O(dirty)].
  void sync(GeometryCache& cache);
  void draw(const glm::mat4& view, const glm::mat4& projection, const DisplayOptions& options,
            const Highlights& highlights);
  std::size_t uploaded_bytes() const;

 private:
  void draw_highlights(const glm::mat4& mvp, const Highlights& highlights, bool presentation);

  GLuint surface_program_ = 0, lines_program_ = 0, points_program_ = 0;
  GpuArray surface_{GpuArray::Layout::Surface}, lines_{GpuArray::Layout::Colored},
      points_{GpuArray::Layout::Colored};
  GpuArray hl_surface_{GpuArray::Layout::Surface}, hl_lines_{GpuArray::Layout::Colored},
      hl_points_{GpuArray::Layout::Colored};
};

}  // namespace dgp::viewer::gl
