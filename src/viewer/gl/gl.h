#pragma once
// OpenGL 3.3 core declarations. GLVND's libGL exports every core entry point on Linux, so
// the prototypes are used directly; GLFW must not include its own GL header.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
