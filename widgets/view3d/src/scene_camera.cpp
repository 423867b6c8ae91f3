// The scene's camera (the default view, the box filling the view left of the colour bar, copies and
// zoom) and picking: a pixel to the sphere or chain under it, a world point to its pixel.
#include <vtkCamera.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "scene_impl.h"

namespace elaston::view3d::detail {

namespace {
// The colour bar's share of the view's half-width (scalarBarRegion() starts at 0.87 of the width).
constexpr double kBarShare = 0.14;
}  // namespace

void Scene::resetCamera(double aspect) {
  const Box& b = d_->net.box;
  const bool haveBox = b.volume() > 0;
  const Vec3 centre = haveBox ? (b.lo + b.hi) * 0.5 : Vec3{0, 0, 0};
  const double az = d_->options.azimuth * M_PI / 180.0, el = d_->options.elevation * M_PI / 180.0;
  const Vec3 dir{std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  cam->SetFocalPoint(centre.x, centre.y, centre.z);
  cam->SetPosition(centre.x + dir.x, centre.y + dir.y, centre.z + dir.z);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(30);
  // The box in the part of the view left of the colour bar: the projection's centre moves left by half
  // the bar's share, and fitDistance() uses the width that is left.
  cam->SetWindowCenter(kBarShare, 0.0);  // (VTK's sign: a positive centre moves the picture left)
  if (haveBox) {
    if (!(aspect > 0)) {
      const int* size = d_->renderer->GetSize();  // 0 x 0 before the renderer has a window
      aspect = size[0] > 0 && size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 1.0;
    }
    // The box's eight corners fill the view (ResetCamera framed the bounding sphere, and the fixed zoom
    // that made up for it cut the lower corner off in landscape images).
    scaleCameraDistance(fitDistance(aspect));
  }
  d_->renderer->ResetCameraClippingRange();
  d_->cameraSet = haveBox;
}

double Scene::fitDistance(double aspect) const {
  constexpr double kMargin = 0.92;  // of the half-width / half-height: a thin border round the box
  // With the projection's centre moved left (resetCamera), the half-width the box may use.
  const double halfWidth =
      1.0 - std::min(0.5, std::abs(d_->renderer->GetActiveCamera()->GetWindowCenter()[0]));
  const Box& b = d_->net.box;
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  double fp[3], pos[3], up[3];
  cam->GetFocalPoint(fp);
  cam->GetPosition(pos);
  cam->GetViewUp(up);
  const Vec3 focal{fp[0], fp[1], fp[2]};
  auto unit = [](Vec3 a) { return a * (1.0 / std::max(norm(a), 1e-300)); };
  const Vec3 v = unit(focal - Vec3{pos[0], pos[1], pos[2]});  // from the camera to the focal point
  const Vec3 r = unit(cross(v, Vec3{up[0], up[1], up[2]}));
  const Vec3 u = cross(r, v);
  const bool parallel = cam->GetParallelProjection() != 0;
  const double t = std::tan(0.5 * cam->GetViewAngle() * M_PI / 180.0);  // the view angle is vertical
  double need = 0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 d =
        Vec3{(k & 1) ? b.hi.x : b.lo.x, (k & 2) ? b.hi.y : b.lo.y, (k & 4) ? b.hi.z : b.lo.z} - focal;
    const double x = std::abs(dot(d, r)) / (aspect * halfWidth), y = std::abs(dot(d, u)), depth = dot(d, v);
    // Parallel: the half-height that holds the corner; perspective: the distance from the focal point at
    // which the corner sits at kMargin of the half-height (or half-width) of the view.
    need = std::max(need, parallel ? std::max(x, y) / kMargin : std::max(x, y) / (kMargin * t) - depth);
  }
  const double now = parallel ? cam->GetParallelScale() : cam->GetDistance();
  return now > 0 && need > 0 ? need / now : 1.0;
}

void Scene::copyCameraFrom(vtkCamera* camera) {
  d_->renderer->GetActiveCamera()->DeepCopy(camera);
  d_->cameraSet = true;
}

void Scene::scaleCameraDistance(double factor) {
  if (!(factor > 0) || factor == 1.0) return;
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  if (cam->GetParallelProjection())
    cam->SetParallelScale(cam->GetParallelScale() * factor);
  else
    cam->Dolly(1.0 / factor);  // Dolly(k) divides the distance to the focal point by k
  d_->renderer->ResetCameraClippingRange();
}

PickResult Scene::pick(double x, double y) const {
  if (!d_->snapshot) return {};
  vtkRenderer* ren = d_->renderer;
  const int* size = ren->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return {};
  ren->ResetCameraClippingRange();
  std::array<double, 4> nearP{}, farP{};
  ren->SetDisplayPoint(x, y, 0.0);
  ren->DisplayToWorld();
  ren->GetWorldPoint(nearP.data());
  ren->SetDisplayPoint(x, y, 1.0);
  ren->DisplayToWorld();
  ren->GetWorldPoint(farP.data());
  if (nearP[3] == 0 || farP[3] == 0) return {};
  const Vec3 pn{nearP[0] / nearP[3], nearP[1] / nearP[3], nearP[2] / nearP[3]};
  const Vec3 pf{farP[0] / farP[3], farP[1] / farP[3], farP[2] / farP[3]};
  Vec3 dir = pf - pn;
  const double len = norm(dir);
  if (!(len > 0)) return {};
  dir *= 1.0 / len;
  vtkCamera* cam = ren->GetActiveCamera();
  PickRay ray;
  ray.direction = dir;
  if (cam->GetParallelProjection()) {
    ray.origin = pn;
    ray.worldPerPixel0 = 2.0 * cam->GetParallelScale() / size[1];
  } else {
    const double* cp = cam->GetPosition();
    ray.origin = {cp[0], cp[1], cp[2]};
    ray.worldPerPixelSlope = 2.0 * std::tan(0.5 * cam->GetViewAngle() * M_PI / 180.0) / size[1];
  }
  return pickForceNetwork(*d_->snapshot, d_->net, d_->options, ray);
}

bool Scene::project(const Vec3& w, double& x, double& y) const {
  vtkRenderer* ren = d_->renderer;
  const int* size = ren->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return false;
  ren->SetWorldPoint(w.x, w.y, w.z, 1.0);
  ren->WorldToDisplay();
  const double* dp = ren->GetDisplayPoint();
  x = dp[0];
  y = dp[1];
  return true;
}

}  // namespace elaston::view3d::detail
