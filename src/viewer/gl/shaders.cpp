#include "viewer/gl/shaders.h"

#include <vector>

#include "mesh/errors.h"

namespace dgp::viewer::gl {
namespace {

constexpr const char* kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 bary;
layout(location = 3) in vec4 color;
uniform mat4 mvp;
uniform mat4 view;
out vec3 v_normal;
out vec3 v_bary;
out vec4 v_color;
out vec3 v_eye;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  v_normal = mat3(view) * normal;
  v_eye = (view * vec4(position, 1.0)).xyz;
  v_bary = bary;
  v_color = color;
}
)";

constexpr const char* kSurfaceFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_bary;
in vec4 v_color;
in vec3 v_eye;
uniform int flat_shading;
uniform int wireframe;
uniform int unlit;
uniform vec3 wire_color;
uniform float wire_width;
out vec4 frag;
void main() {
  if (v_color.a == 0.0) discard;
  vec3 c = v_color.rgb;
  if (unlit == 0) {
    vec3 n = flat_shading == 1 ? cross(dFdx(v_eye), dFdy(v_eye)) : v_normal;
    float d = length(n) > 0.0 ? abs(dot(normalize(n), normalize(-v_eye))) : 1.0;  // headlight
    c = c * (0.3 + 0.7 * d) + vec3(0.06) * pow(d, 24.0);
  }
  if (wireframe == 1) {
    vec3 a = smoothstep(vec3(0.0), fwidth(v_bary) * wire_width, v_bary);
    c = mix(wire_color, c, min(min(a.x, a.y), a.z));
  }
  frag = vec4(c, 1.0);
}
)";

constexpr const char* kLinesVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
uniform mat4 mvp;
uniform int show_arrows;
uniform int show_boundary;
uniform float depth_bias;
out vec3 v_color;
void main() {
  int kind = int(color.a * 255.0 + 0.5);  // 0 blank, 1 arrow, 2 boundary, 255 highlight
  bool hidden = kind == 0 || (kind == 1 && show_arrows == 0) || (kind == 2 && show_boundary == 0);
  gl_Position = hidden ? vec4(2.0, 2.0, 2.0, 1.0) : mvp * vec4(position, 1.0);
  gl_Position.z -= depth_bias * gl_Position.w;
  v_color = color.rgb;
}
)";

constexpr const char* kPointsVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
uniform mat4 mvp;
uniform float point_size;
uniform float depth_bias;
out vec4 v_color;
void main() {
  gl_Position = color.a == 0.0 ? vec4(2.0, 2.0, 2.0, 1.0) : mvp * vec4(position, 1.0);
  gl_Position.z -= depth_bias * gl_Position.w;
  gl_PointSize = point_size;
  v_color = color;
}
)";

constexpr const char* kFlatFragment = R"(#version 330 core
in vec3 v_color;
out vec4 frag;
void main() { frag = vec4(v_color, 1.0); }
)";

constexpr const char* kPointsFragment = R"(#version 330 core
in vec4 v_color;
out vec4 frag;
void main() {
  if (length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  frag = vec4(v_color.rgb, 1.0);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::vector<char> log(4096);
    glGetShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    throw Error(std::string("make_program: a shader does not compile: ") + log.data());
  }
  return shader;
}

}  // namespace

GLuint make_program(Program program) {
  const char* vertex = program == Program::Surface ? kSurfaceVertex
                       : program == Program::Lines ? kLinesVertex
                                                   : kPointsVertex;
  const char* fragment = program == Program::Surface ? kSurfaceFragment
                         : program == Program::Lines ? kFlatFragment
                                                     : kPointsFragment;
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint id = glCreateProgram();
  glAttachShader(id, vs);
  glAttachShader(id, fs);
  glLinkProgram(id);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::vector<char> log(4096);
    glGetProgramInfoLog(id, GLsizei(log.size()), nullptr, log.data());
    glDeleteProgram(id);
    throw Error(std::string("make_program: a program does not link: ") + log.data());
  }
  return id;
}

}  // namespace dgp::viewer::gl
