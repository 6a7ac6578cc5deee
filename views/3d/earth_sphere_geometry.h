#pragma once
// A unit sphere in the Earth-fixed frame (Z to the North Pole, X to longitude 0) whose texture
// coordinates follow an equirectangular map: u from longitude -180 to +180 deg, v from the South
// to the North Pole, so xplanet's earth.jpg (and any plate carree map) lands where it belongs.
// Qt3DExtras::QSphereMesh puts its poles on Y and runs longitude westwards, hence our own.

#include <Qt3DCore/QGeometry>

namespace leme::views {

class EarthSphereGeometry : public Qt3DCore::QGeometry {
    Q_OBJECT
  public:
    explicit EarthSphereGeometry(int latitudeSteps = 90, int longitudeSteps = 180,
                                 Qt3DCore::QNode* parent = nullptr);

    int indexCount() const { return indexCount_; }

  private:
    int indexCount_ = 0;
};

}  // namespace leme::views
