// What a render becomes on disk: PNG gets exposure, the tone curve and the sRGB transfer (8 bit);
// EXR keeps linear half floats (exposure applied, no tone curve). Written atomically.
//
//   Result<Image> img = renderer->renderImage(world, camera, {});
//   Status s = saveRender("out.png", *img, scene.render.exposure, scene.render.tonemap);
#pragma once
#include <string>

#include "asset/Image.h"
#include "core/Result.h"
#include "scene/Scene.h"

namespace scree {

Status saveRender(const std::string& path, const Image& linear, float exposure, Tonemap op = Tonemap::Aces);
float tonemap(Tonemap op, float linear);
// A pixel of a DebugView::InstanceId render: the instance's row, or -1 where nothing was drawn.
int decodeInstanceId(const float* rgba);

}  // namespace scree
