// OSMesa (with its OpenGL) and assimp, opened on first use with dlopen instead
// of linked: libOSMesa pulls in libLLVM (llvmpipe), libz3 and a dozen more, and
// assimp its importers; loading and relocating them was most of every process's
// start (perf: 47 % of `mrknee --version` in the dynamic loader and as much in
// the kernel mapping them), though only rendering uses them. docs/ARCHITECTURE.md, "Platform facts" 2
// holds: libOSMesa is the only GL library opened.
//
// renderer.cpp, gl_programs.h and mesh.cpp include this after the GL and assimp headers; each
// function they call is a macro that goes through the table, loaded once.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <assimp/cimport.h>

namespace mrknee::viz::lazy {

#define MRKNEE_OSMESA_FUNCTIONS(X)                                                                                    \
  X(OSMesaCreateContextAttribs) X(OSMesaDestroyContext) X(OSMesaGetCurrentContext) X(OSMesaMakeCurrent)              \
  X(glAttachShader) X(glBindBuffer) X(glBindFramebuffer) X(glBindRenderbuffer) X(glBindTexture) X(glBindVertexArray) \
  X(glBlendFunc) X(glBufferData) X(glCheckFramebufferStatus) X(glClear) X(glClearColor) X(glCompileShader)           \
  X(glCreateProgram) X(glCreateShader) X(glDeleteShader) X(glDepthMask) X(glDisable) X(glDrawArrays) X(glEnable)     \
  X(glEnableVertexAttribArray) X(glFramebufferRenderbuffer) X(glFramebufferTexture2D) X(glFrontFace) X(glGenBuffers) \
  X(glGenFramebuffers) X(glGenRenderbuffers) X(glGenTextures) X(glGenVertexArrays) X(glGetError) X(glGetProgramiv)   \
  X(glGetShaderInfoLog) X(glGetShaderiv) X(glGetString) X(glGetUniformLocation) X(glLinkProgram) X(glPixelStorei)    \
  X(glReadPixels) X(glRenderbufferStorage) X(glRenderbufferStorageMultisample) X(glScissor) X(glShaderSource)        \
  X(glTexImage2DMultisample) X(glUniform1i) X(glUniform4f) X(glUniformMatrix3fv) X(glUniformMatrix4fv)               \
  X(glUseProgram) X(glVertexAttribPointer) X(glViewport)

#define MRKNEE_ASSIMP_FUNCTIONS(X)                                                                            \
  X(aiCreatePropertyStore) X(aiSetImportPropertyFloat) X(aiImportFileExWithProperties) X(aiReleaseImport) \
  X(aiReleasePropertyStore) X(aiGetErrorString)

#define MRKNEE_LAZY_POINTER(f) decltype(&::f) f = nullptr;
struct OsMesa {
  MRKNEE_OSMESA_FUNCTIONS(MRKNEE_LAZY_POINTER)
};
struct Assimp {
  MRKNEE_ASSIMP_FUNCTIONS(MRKNEE_LAZY_POINTER)
};
#undef MRKNEE_LAZY_POINTER

// Open the library on the first call (thread-safe); throw std::runtime_error
// naming the library and the missing symbol when it cannot be had.
const OsMesa& osmesa();
const Assimp& assimp();

}  // namespace mrknee::viz::lazy

#ifndef MRKNEE_LAZY_LIBS_IMPL
#define MRKNEE_LAZY_CALL_OSMESA(f) (::mrknee::viz::lazy::osmesa().f)
#define MRKNEE_LAZY_CALL_ASSIMP(f) (::mrknee::viz::lazy::assimp().f)
#define OSMesaCreateContextAttribs MRKNEE_LAZY_CALL_OSMESA(OSMesaCreateContextAttribs)
#define OSMesaDestroyContext MRKNEE_LAZY_CALL_OSMESA(OSMesaDestroyContext)
#define OSMesaGetCurrentContext MRKNEE_LAZY_CALL_OSMESA(OSMesaGetCurrentContext)
#define OSMesaMakeCurrent MRKNEE_LAZY_CALL_OSMESA(OSMesaMakeCurrent)
#define glAttachShader MRKNEE_LAZY_CALL_OSMESA(glAttachShader)
#define glBindBuffer MRKNEE_LAZY_CALL_OSMESA(glBindBuffer)
#define glBindFramebuffer MRKNEE_LAZY_CALL_OSMESA(glBindFramebuffer)
#define glBindRenderbuffer MRKNEE_LAZY_CALL_OSMESA(glBindRenderbuffer)
#define glBindTexture MRKNEE_LAZY_CALL_OSMESA(glBindTexture)
#define glBindVertexArray MRKNEE_LAZY_CALL_OSMESA(glBindVertexArray)
#define glBlendFunc MRKNEE_LAZY_CALL_OSMESA(glBlendFunc)
#define glBufferData MRKNEE_LAZY_CALL_OSMESA(glBufferData)
#define glCheckFramebufferStatus MRKNEE_LAZY_CALL_OSMESA(glCheckFramebufferStatus)
#define glClear MRKNEE_LAZY_CALL_OSMESA(glClear)
#define glClearColor MRKNEE_LAZY_CALL_OSMESA(glClearColor)
#define glCompileShader MRKNEE_LAZY_CALL_OSMESA(glCompileShader)
#define glCreateProgram MRKNEE_LAZY_CALL_OSMESA(glCreateProgram)
#define glCreateShader MRKNEE_LAZY_CALL_OSMESA(glCreateShader)
#define glDeleteShader MRKNEE_LAZY_CALL_OSMESA(glDeleteShader)
#define glDepthMask MRKNEE_LAZY_CALL_OSMESA(glDepthMask)
#define glDisable MRKNEE_LAZY_CALL_OSMESA(glDisable)
#define glDrawArrays MRKNEE_LAZY_CALL_OSMESA(glDrawArrays)
#define glEnable MRKNEE_LAZY_CALL_OSMESA(glEnable)
#define glEnableVertexAttribArray MRKNEE_LAZY_CALL_OSMESA(glEnableVertexAttribArray)
#define glFramebufferRenderbuffer MRKNEE_LAZY_CALL_OSMESA(glFramebufferRenderbuffer)
#define glFramebufferTexture2D MRKNEE_LAZY_CALL_OSMESA(glFramebufferTexture2D)
#define glFrontFace MRKNEE_LAZY_CALL_OSMESA(glFrontFace)
#define glGenBuffers MRKNEE_LAZY_CALL_OSMESA(glGenBuffers)
#define glGenFramebuffers MRKNEE_LAZY_CALL_OSMESA(glGenFramebuffers)
#define glGenRenderbuffers MRKNEE_LAZY_CALL_OSMESA(glGenRenderbuffers)
#define glGenTextures MRKNEE_LAZY_CALL_OSMESA(glGenTextures)
#define glGenVertexArrays MRKNEE_LAZY_CALL_OSMESA(glGenVertexArrays)
#define glGetError MRKNEE_LAZY_CALL_OSMESA(glGetError)
#define glGetProgramiv MRKNEE_LAZY_CALL_OSMESA(glGetProgramiv)
#define glGetShaderInfoLog MRKNEE_LAZY_CALL_OSMESA(glGetShaderInfoLog)
#define glGetShaderiv MRKNEE_LAZY_CALL_OSMESA(glGetShaderiv)
#define glGetString MRKNEE_LAZY_CALL_OSMESA(glGetString)
#define glGetUniformLocation MRKNEE_LAZY_CALL_OSMESA(glGetUniformLocation)
#define glLinkProgram MRKNEE_LAZY_CALL_OSMESA(glLinkProgram)
#define glPixelStorei MRKNEE_LAZY_CALL_OSMESA(glPixelStorei)
#define glReadPixels MRKNEE_LAZY_CALL_OSMESA(glReadPixels)
#define glRenderbufferStorage MRKNEE_LAZY_CALL_OSMESA(glRenderbufferStorage)
#define glRenderbufferStorageMultisample MRKNEE_LAZY_CALL_OSMESA(glRenderbufferStorageMultisample)
#define glScissor MRKNEE_LAZY_CALL_OSMESA(glScissor)
#define glShaderSource MRKNEE_LAZY_CALL_OSMESA(glShaderSource)
#define glTexImage2DMultisample MRKNEE_LAZY_CALL_OSMESA(glTexImage2DMultisample)
#define glUniform1i MRKNEE_LAZY_CALL_OSMESA(glUniform1i)
#define glUniform4f MRKNEE_LAZY_CALL_OSMESA(glUniform4f)
#define glUniformMatrix3fv MRKNEE_LAZY_CALL_OSMESA(glUniformMatrix3fv)
#define glUniformMatrix4fv MRKNEE_LAZY_CALL_OSMESA(glUniformMatrix4fv)
#define glUseProgram MRKNEE_LAZY_CALL_OSMESA(glUseProgram)
#define glVertexAttribPointer MRKNEE_LAZY_CALL_OSMESA(glVertexAttribPointer)
#define glViewport MRKNEE_LAZY_CALL_OSMESA(glViewport)
#define aiCreatePropertyStore MRKNEE_LAZY_CALL_ASSIMP(aiCreatePropertyStore)
#define aiSetImportPropertyFloat MRKNEE_LAZY_CALL_ASSIMP(aiSetImportPropertyFloat)
#define aiImportFileExWithProperties MRKNEE_LAZY_CALL_ASSIMP(aiImportFileExWithProperties)
#define aiReleaseImport MRKNEE_LAZY_CALL_ASSIMP(aiReleaseImport)
#define aiReleasePropertyStore MRKNEE_LAZY_CALL_ASSIMP(aiReleasePropertyStore)
#define aiGetErrorString MRKNEE_LAZY_CALL_ASSIMP(aiGetErrorString)
#endif
