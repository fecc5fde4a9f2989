#pragma once
// The viewer's GLSL programs: lit surface with a wireframe from distance-to-edge
// coordinates, lines whose kind (arrow, boundary) can be hidden, round points.

#include <string>

#include "viewer/gl/gl.h"

namespace dgp::viewer::gl {

enum class Program { Surface, Lines, Points };

// Compiles and links one program. \throw Error with the GL info log on failure.
GLuint make_program(Program program);

}  // namespace dgp::viewer::gl
