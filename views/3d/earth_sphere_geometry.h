#pragma once
// A unit sphere in the Earth-fixed frame (Z to the North Pole, X to longitude 0) whose texture
// coordinates follow an equirectangular map: u from longitude -180 to +180 deg, v from the South
// to the North Pole, so xplanet's earth.jpg (and any plate carree map) lands where it belongs.
// Qt3DExtras::QSphereMesh puts its poles on Y and runs longitude westwards, hence our own.
// 5 deg steps by default: the limb then strays from a true circle by R (1 - cos 2.5 deg), under
// half a pixel for an Earth 500 pixels across, and the texture carries the detail. Without a GPU
// every triangle costs Mesa its setup and binning whatever its size: the 1 deg sphere (32 400
// triangles) made the orbit view's frame three times the attitude view's.

#include <Qt3DCore/QGeometry>

namespace leme::views {

class EarthSphereGeometry : public Qt3DCore::QGeometry {
    Q_OBJECT
  public:
    explicit EarthSphereGeometry(int latitudeSteps = 36, int longitudeSteps = 72,
                                 Qt3DCore::QNode* parent = nullptr);

    int indexCount() const { return indexCount_; }

  private:
    int indexCount_ = 0;
};

}  // namespace leme::views
