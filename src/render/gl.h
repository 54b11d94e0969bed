/*
 * render/gl.h - private to src/render: the OSMesa and OpenGL entry points the
 * canvas draws with, loaded from libOSMesa at the first canvas, not linked.
 *
 * Why: linking libOSMesa pulls in Mesa's llvmpipe and LLVM (about twenty
 * shared libraries). Every process that links the renderer then pays for
 * them at start, about 24 ms and 42 MB resident, whether it draws an image
 * or not; imoabc-plan without --png spent more time starting than planning.
 * Loaded on demand, only a process that draws pays, and a robot's computer
 * without Mesa still plans (a PNG then fails with a message naming the
 * library).
 *
 * The library is libOSMesa.so.8 (or .so.6, or libOSMesa.so), found as the
 * dynamic loader finds any library, or the one the environment variable
 * IMOABC_OSMESA_LIBRARY names (a file name or path; then no other).
 *
 * The table is filled once per process and never unloaded (Mesa does not
 * support being unloaded and reloaded). Not thread-safe: the renderer draws
 * from one thread.
 */
#ifndef IMOABC_RENDER_GL_H
#define IMOABC_RENDER_GL_H

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "imoabc/error.h"

/* X(return type, name, parameter list): every entry point the canvas uses,
 * under its own name, so a call reads gl->glBegin(GL_QUADS). */
#define IMOABC_RND_GL_ENTRIES(X)                                                                   \
    X(OSMesaContext, OSMesaCreateContextExt,                                                       \
      (GLenum format, GLint depth, GLint stencil, GLint accum, OSMesaContext share))               \
    X(GLboolean, OSMesaMakeCurrent,                                                                \
      (OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height))               \
    X(void, OSMesaGetIntegerv, (GLint pname, GLint *value))                                        \
    X(void, OSMesaDestroyContext, (OSMesaContext ctx))                                             \
    X(void, glBegin, (GLenum mode))                                                                \
    X(void, glEnd, (void))                                                                         \
    X(void, glVertex2d, (GLdouble x, GLdouble y))                                                  \
    X(void, glTexCoord2d, (GLdouble s, GLdouble t))                                                \
    X(void, glColor4ub, (GLubyte r, GLubyte g, GLubyte b, GLubyte a))                              \
    X(void, glEnable, (GLenum cap))                                                                \
    X(void, glDisable, (GLenum cap))                                                               \
    X(void, glBlendFunc, (GLenum sfactor, GLenum dfactor))                                         \
    X(void, glScissor, (GLint x, GLint y, GLsizei width, GLsizei height))                          \
    X(void, glViewport, (GLint x, GLint y, GLsizei width, GLsizei height))                         \
    X(void, glMatrixMode, (GLenum mode))                                                           \
    X(void, glLoadIdentity, (void))                                                                \
    X(void, glOrtho,                                                                               \
      (GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val,            \
       GLdouble far_val))                                                                          \
    X(void, glClearColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a))                        \
    X(void, glClear, (GLbitfield mask))                                                            \
    X(GLenum, glGetError, (void))                                                                  \
    X(void, glGetIntegerv, (GLenum pname, GLint *params))                                          \
    X(void, glFinish, (void))                                                                      \
    X(void, glPixelStorei, (GLenum pname, GLint param))                                            \
    X(void, glReadPixels,                                                                          \
      (GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,                \
       GLvoid *pixels))                                                                            \
    X(void, glGenTextures, (GLsizei n, GLuint *textures))                                          \
    X(void, glDeleteTextures, (GLsizei n, const GLuint *textures))                                 \
    X(void, glBindTexture, (GLenum target, GLuint texture))                                        \
    X(void, glTexParameteri, (GLenum target, GLenum pname, GLint param))                           \
    X(void, glTexEnvi, (GLenum target, GLenum pname, GLint param))                                 \
    X(void, glTexImage2D,                                                                          \
      (GLenum target, GLint level, GLint internal_format, GLsizei width, GLsizei height,           \
       GLint border, GLenum format, GLenum type, const GLvoid *pixels))                            \
    X(void, glGenRenderbuffers, (GLsizei n, GLuint *renderbuffers))                                \
    X(void, glDeleteRenderbuffers, (GLsizei n, const GLuint *renderbuffers))                       \
    X(void, glBindRenderbuffer, (GLenum target, GLuint renderbuffer))                              \
    X(void, glRenderbufferStorage,                                                                 \
      (GLenum target, GLenum internal_format, GLsizei width, GLsizei height))                      \
    X(void, glRenderbufferStorageMultisample,                                                      \
      (GLenum target, GLsizei samples, GLenum internal_format, GLsizei width, GLsizei height))     \
    X(void, glGenFramebuffers, (GLsizei n, GLuint *framebuffers))                                  \
    X(void, glDeleteFramebuffers, (GLsizei n, const GLuint *framebuffers))                         \
    X(void, glBindFramebuffer, (GLenum target, GLuint framebuffer))                                \
    X(void, glFramebufferRenderbuffer,                                                             \
      (GLenum target, GLenum attachment, GLenum renderbuffer_target, GLuint renderbuffer))         \
    X(GLenum, glCheckFramebufferStatus, (GLenum target))                                           \
    X(void, glBlitFramebuffer,                                                                     \
      (GLint src_x0, GLint src_y0, GLint src_x1, GLint src_y1, GLint dst_x0, GLint dst_y0,         \
       GLint dst_x1, GLint dst_y1, GLbitfield mask, GLenum filter))

/* ret and params are a type and a parameter list: they cannot be put in
 * parentheses, which bugprone-macro-parentheses asks for. */
#define IMOABC_RND_GL_MEMBER(ret, name, params) ret(*name) params; /* NOLINT */
typedef struct {
    IMOABC_RND_GL_ENTRIES(IMOABC_RND_GL_MEMBER)
} imoabc_rnd_gl_t;
#undef IMOABC_RND_GL_MEMBER

/* The entry points, loaded at the first call; NULL when libOSMesa cannot be
 * loaded or lacks one of them (err says which library and symbol, and how
 * to install it). Later calls return the same table, or fail the same way. */
const imoabc_rnd_gl_t *imoabc_rnd_gl(imoabc_error_t *err);

#endif
