// Built on purpose by the layering test: scene/ must not see render/. This include has to fail.
#include "render/Renderer.h"
