#pragma once
// The frontal projection (body-frame x horizontal, z vertical) of a point
// cloud as a binary OpenCV image, cleaned by a morphological closing so the
// sparse samples become one solid figure while the gaps stay open.
#include "core/Types.h"
#include <opencv2/core.hpp>
#include <vector>

namespace sf {

class FrontalSilhouette {
public:
  FrontalSilhouette(const std::vector<Vec3>& bodyPoints, double pixelMm, int closeKernelPx);
  // A closing by a kernelWidthPx x kernelHeightPx rectangle: tall and narrow
  // fills the sparse samples up and down while keeping gaps a few pixels wide.
  FrontalSilhouette(const std::vector<Vec3>& bodyPoints, double pixelMm, int kernelWidthPx,
                    int kernelHeightPx);

  const cv::Mat& mask() const { return mask_; }   // CV_8U, 255 = body
  double pixelMm() const { return pixel_; }
  // Pixel <-> body-frame (x, z); row 0 is the top of the image.
  cv::Point toPixel(double x, double z) const;
  double columnX(int col) const { return x0_ + (col + 0.5) * pixel_; }
  double rowZ(int row) const { return z0_ + (mask_.rows - row - 0.5) * pixel_; }
  int rows() const { return mask_.rows; }
  int cols() const { return mask_.cols; }

private:
  FrontalSilhouette(const std::vector<Vec3>& bodyPoints, double pixelMm, const cv::Mat& kernel);

  cv::Mat mask_;
  double pixel_, x0_ = 0, z0_ = 0;
};

}  // namespace sf
