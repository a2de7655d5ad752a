#include "render/render_context.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "common/errors.h"

namespace xstiff {

RenderContext::RenderContext(const mjModel* m, const RenderSettings& settings)
    : settings_(settings) {
  XSTIFF_CHECK(m != nullptr);
  if (settings.width < 16 || settings.height < 16) {
    throw InputError("frame size " + std::to_string(settings.width) + "x" +
                             std::to_string(settings.height) +
                             " is too small; use at least 16x16 pixels.");
  }
  gl_ = GlContext::ForThread();
  gl_->MakeCurrent();

  // check the size against the driver before MuJoCo tries: its own failure exits the process
  const int limit = gl_->MaxRenderbufferSize();
  if (settings.width > limit || settings.height > limit) {
    throw InputError("frame size " + std::to_string(settings.width) + "x" +
                             std::to_string(settings.height) + " exceeds the GL limit of " +
                             std::to_string(limit) + " pixels per side (" +
                             gl_->Description() + "); choose a smaller render width/height.");
  }

  // raise the offscreen size in a private copy, never in the caller's model
  model_ = mj_copyModel(nullptr, m);
  if (!model_) throw RunError("RenderContext: mj_copyModel failed");
  model_->vis.global.offwidth = std::max(model_->vis.global.offwidth, settings.width);
  model_->vis.global.offheight = std::max(model_->vis.global.offheight, settings.height);
  model_->vis.quality.offsamples = settings.samples;
  model_->vis.quality.shadowsize = settings.shadow_size;

  mjr_defaultContext(&con_);
  mjr_makeContext(model_, &con_, settings.font_scale);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);

  // mjr_setBuffer falls back to the tiny window buffer if the offscreen one is missing;
  // rendering on would produce a black image, so refuse instead
  if (con_.currentBuffer != mjFB_OFFSCREEN || con_.offWidth < settings.width ||
      con_.offHeight < settings.height) {
    const std::string got = std::to_string(con_.offWidth) + "x" + std::to_string(con_.offHeight);
    mjr_freeContext(&con_);
    mj_deleteModel(model_);
    throw RunError("MuJoCo could not create a " + std::to_string(settings.width) +
                             "x" + std::to_string(settings.height) +
                             " offscreen buffer (got " + got + ") with " + gl_->Description());
  }
}

RenderContext::~RenderContext() {
  gl_->MakeCurrent();
  mjr_freeContext(&con_);
  mj_deleteModel(model_);
}

void RenderContext::CheckCompatible(const mjModel* other) const {
  const bool same = other && other->nmesh == model_->nmesh && other->ntex == model_->ntex &&
                    other->nhfield == model_->nhfield && other->nskin == model_->nskin &&
                    other->nmeshvert == model_->nmeshvert;
  if (!same) {
    throw InputError(
        "the compare layout draws both variants with one set of uploaded meshes and textures, "
        "so both must use the same model geometry; render the variants separately instead.");
  }
}

void RenderContext::Bind() {
  gl_->MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
}

void RenderContext::ReadFrame(Image& image) {
  ReadFrameBottomUp(image);
  FlipRows(image);
}

void RenderContext::ReadFrameBottomUp(Image& image) {
  Bind();
  if (image.width != settings_.width || image.height != settings_.height) {
    image = Image(settings_.width, settings_.height);
  }
  mjr_readPixels(image.rgb.data(), nullptr, FullViewport(), &con_);
}

}  // namespace xstiff
