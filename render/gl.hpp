// The OpenGL 3.3 core API as prototypes (GL_GLEXT_PROTOTYPES): render/ calls gl* directly and
// links no GL library; the executable links one provider (libOSMesa or libGL). Not for loaders.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
