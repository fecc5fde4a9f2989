#include "viewer/gl/renderer.h"

#include <algorithm>
#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

#include "viewer/gl/shaders.h"

namespace dgp::viewer::gl {

GpuArray::GpuArray(Layout layout) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto attribute = [](GLuint i, GLint n, GLenum type, GLboolean normalized, GLsizei stride,
                            std::size_t offset) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, n, type, normalized, stride, reinterpret_cast<const void*>(offset));
  };
  if (layout == Layout::Surface) {
    constexpr GLsizei s = sizeof(SurfaceVertex);
    attribute(0, 3, GL_FLOAT, GL_FALSE, s, offsetof(SurfaceVertex, position));
    attribute(1, 3, GL_FLOAT, GL_FALSE, s, offsetof(SurfaceVertex, normal));
    attribute(2, 3, GL_FLOAT, GL_FALSE, s, offsetof(SurfaceVertex, bary));
    attribute(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, s, offsetof(SurfaceVertex, color));
  } else {
    static_assert(sizeof(LineVertex) == sizeof(PointVertex));
    constexpr GLsizei s = sizeof(LineVertex);
    attribute(0, 3, GL_FLOAT, GL_FALSE, s, offsetof(LineVertex, position));
    attribute(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, s, offsetof(LineVertex, color));
  }
  glBindVertexArray(0);
}

GpuArray::~GpuArray() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void GpuArray::sync(const void* data, std::size_t count, std::size_t stride,
                    const std::vector<Range>& dirty, bool all) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  count_ = count;
  if (count > capacity_) {
    capacity_ = std::max<std::size_t>(count + count / 2, 64);  // room to grow without re-uploads
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacity_ * stride), nullptr, GL_DYNAMIC_DRAW);
    all = true;
  }
  const auto* bytes = static_cast<const std::byte*>(data);
  if (all) {
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(count * stride), bytes);
    uploaded_ += count * stride;
    return;
  }
  for (const Range& r : dirty) {
    const std::size_t end = std::min(r.end, count);
    if (r.begin >= end) continue;
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(r.begin * stride),
                    GLsizeiptr((end - r.begin) * stride), bytes + r.begin * stride);
    uploaded_ += (end - r.begin) * stride;
  }
}

void GpuArray::draw(GLenum mode) const {
  if (count_ == 0) return;
  glBindVertexArray(vao_);
  glDrawArrays(mode, 0, GLsizei(count_));
}

MeshRenderer::MeshRenderer()
    : surface_program_(make_program(Program::Surface)),
      lines_program_(make_program(Program::Lines)),
      points_program_(make_program(Program::Points)) {}

MeshRenderer::~MeshRenderer() {
  glDeleteProgram(surface_program_);
  glDeleteProgram(lines_program_);
  glDeleteProgram(points_program_);
}

void MeshRenderer::sync(GeometryCache& cache) {
  const DirtyRanges dirty = cache.take_dirty();
  surface_.sync(cache.surface().data(), cache.surface().size(), sizeof(SurfaceVertex),
                dirty.surface, dirty.all);
  lines_.sync(cache.lines().data(), cache.lines().size(), sizeof(LineVertex), dirty.lines,
              dirty.all);
  points_.sync(cache.points().data(), cache.points().size(), sizeof(PointVertex), dirty.points,
               dirty.all);
}

std::size_t MeshRenderer::uploaded_bytes() const {
  return surface_.uploaded_bytes() + lines_.uploaded_bytes() + points_.uploaded_bytes();
}

namespace {
void uniform(GLuint program, const char* name, int value) {
  glUniform1i(glGetUniformLocation(program, name), value);
}
void uniform(GLuint program, const char* name, float value) {
  glUniform1f(glGetUniformLocation(program, name), value);
}
void uniform(GLuint program, const char* name, const glm::mat4& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, glm::value_ptr(m));
}
}  // namespace

void MeshRenderer::draw(const glm::mat4& view, const glm::mat4& projection,
                        const DisplayOptions& options, const Highlights& highlights) {
  const glm::mat4 mvp = projection * view;
  const float scale = options.presentation ? 2.0f : 1.0f;
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);  // lines and points win the depth test against the surface
  glUseProgram(surface_program_);
  uniform(surface_program_, "mvp", mvp);
  uniform(surface_program_, "view", view);
  uniform(surface_program_, "flat_shading", options.shading == Shading::Flat ? 1 : 0);
  uniform(surface_program_, "wireframe", options.wireframe ? 1 : 0);
  uniform(surface_program_, "unlit", 0);
  uniform(surface_program_, "wire_width", 1.2f * scale);
  const Rgba& wire = colors::kWire;
  glUniform3f(glGetUniformLocation(surface_program_, "wire_color"), wire[0] / 255.f,
              wire[1] / 255.f, wire[2] / 255.f);
  surface_.draw(GL_TRIANGLES);
  glUseProgram(lines_program_);
  uniform(lines_program_, "mvp", mvp);
  uniform(lines_program_, "show_arrows", options.arrows ? 1 : 0);
  uniform(lines_program_, "show_boundary", options.boundary ? 1 : 0);
  uniform(lines_program_, "depth_bias", 0.0005f);
  glLineWidth(options.boundary ? 2.0f * scale : 1.0f);
  lines_.draw(GL_LINES);
  glLineWidth(1.0f);
  if (options.vertices) {
    glUseProgram(points_program_);
    uniform(points_program_, "mvp", mvp);
    uniform(points_program_, "point_size", 5.0f * scale);
    uniform(points_program_, "depth_bias", 0.0005f);
    points_.draw(GL_POINTS);
  }
  draw_highlights(mvp, highlights, options.presentation);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void MeshRenderer::draw_highlights(const glm::mat4& mvp, const Highlights& h, bool presentation) {
  const float scale = presentation ? 2.0f : 1.0f;
  hl_surface_.sync(h.triangles.data(), h.triangles.size(), sizeof(SurfaceVertex), {}, true);
  hl_lines_.sync(h.lines.data(), h.lines.size(), sizeof(LineVertex), {}, true);
  hl_points_.sync(h.points.data(), h.points.size(), sizeof(PointVertex), {}, true);
  glPolygonOffset(0.5f, 0.5f);  // a highlighted face lies on its own face
  glUseProgram(surface_program_);
  uniform(surface_program_, "unlit", 1);
  uniform(surface_program_, "wireframe", 0);
  hl_surface_.draw(GL_TRIANGLES);
  glUseProgram(lines_program_);
  uniform(lines_program_, "show_arrows", 1);
  uniform(lines_program_, "depth_bias", 0.002f);
  glLineWidth(4.0f * scale);
  hl_lines_.draw(GL_LINES);
  glLineWidth(1.0f);
  glUseProgram(points_program_);
  uniform(points_program_, "mvp", mvp);
  uniform(points_program_, "point_size", 12.0f * scale);
  uniform(points_program_, "depth_bias", 0.002f);
  hl_points_.draw(GL_POINTS);
}

}  // namespace dgp::viewer::gl
