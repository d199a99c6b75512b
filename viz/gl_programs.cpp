// The renderer's GL programs (viz/gl_programs.h): the shading of the meshes
// and the multisample resolve, compiled and linked in the current context.
#include "viz/gl_programs.h"

#include <stdexcept>
#include <string>

namespace mrknee::viz {

namespace {

const char* const kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat3 normal_to_eye;
out vec3 n_eye;
void main() {
  n_eye = normal_to_eye * normal;
  gl_Position = mvp * vec4(position, 1.0);
})";

// A key light from above the viewer's left shoulder and a little fill from the
// viewer, as a headlight (MuJoCo's default scene lights the same way).
const char* const kFragmentShader = R"(#version 330 core
in vec3 n_eye;
uniform vec4 color;
uniform bool lit;
out vec4 frag;
void main() {
  if (!lit) { frag = color; return; }
  vec3 n = normalize(n_eye);
  if (!gl_FrontFacing) n = -n;
  const vec3 key = normalize(vec3(-0.35, 0.55, 1.0));
  float shade = 0.30 + 0.55 * max(dot(n, key), 0.0) + 0.15 * max(n.z, 0.0);
  frag = vec4(color.rgb * shade, color.a);
})";

// The multisample resolve: each pixel the mean of its samples. On llvmpipe this
// draw is about four times faster than glBlitFramebuffer's resolve (measured
// here at 1280x720 4x: 5 ms against 17 to 20 ms for clear, resolve and read).
const char* const kResolveVertexShader = R"(#version 330 core
void main() {  // one triangle over the whole viewport
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
})";
std::string resolveFragmentShader(int samples) {
  return "#version 330 core\n#define SAMPLES " + std::to_string(samples) + R"(
uniform sampler2DMS image;
out vec4 frag;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < SAMPLES; ++i) sum += texelFetch(image, p, i);
  frag = sum / float(SAMPLES);
})";
}

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("viz: shader does not compile: ") + log);
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("viz: shaders do not link");
  return program;
}

}  // namespace

GLuint meshProgram() { return link(kVertexShader, kFragmentShader); }
GLuint resolveProgram(int samples) { return link(kResolveVertexShader, resolveFragmentShader(samples).c_str()); }

}  // namespace mrknee::viz
