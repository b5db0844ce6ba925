#include "landmarks/FrontalSilhouette.h"
#include "core/Error.h"
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>

namespace sf {

FrontalSilhouette::FrontalSilhouette(const std::vector<Vec3>& pts, double pixelMm, int kernelPx)
    : FrontalSilhouette(pts, pixelMm,
                        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(kernelPx, kernelPx))) {}

FrontalSilhouette::FrontalSilhouette(const std::vector<Vec3>& pts, double pixelMm,
                                     int kernelWidthPx, int kernelHeightPx)
    : FrontalSilhouette(pts, pixelMm,
                        cv::getStructuringElement(cv::MORPH_RECT,
                                                  cv::Size(kernelWidthPx, kernelHeightPx))) {}

FrontalSilhouette::FrontalSilhouette(const std::vector<Vec3>& pts, double pixelMm,
                                     const cv::Mat& kernel)
    : pixel_(pixelMm) {
  float minX = 1e30f, maxX = -1e30f, maxZ = -1e30f, minZ = 1e30f;
  for (const Vec3& p : pts) {
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
    minZ = std::min(minZ, p.z());
    maxZ = std::max(maxZ, p.z());
  }
  const double margin = 10 * pixelMm;
  x0_ = minX - margin;
  z0_ = minZ - margin;
  const int cols = int(std::ceil((maxX - x0_ + margin) / pixelMm));
  const int rows = int(std::ceil((maxZ - z0_ + margin) / pixelMm));
  if (cols <= 0 || rows <= 0 || cols > 20000 || rows > 20000)
    throw Error(ErrorKind::BadInput, "frontal projection has an implausible size", {}, "landmarks");
  mask_ = cv::Mat::zeros(rows, cols, CV_8U);
  for (const Vec3& p : pts) {
    const cv::Point px = toPixel(p.x(), p.z());
    mask_.at<uint8_t>(px.y, px.x) = 255;
  }
  const cv::Mat raw = mask_.clone();
  cv::morphologyEx(raw, mask_, cv::MORPH_CLOSE, kernel);
}

cv::Point FrontalSilhouette::toPixel(double x, double z) const {
  const int col = std::clamp(int((x - x0_) / pixel_), 0, mask_.cols > 0 ? mask_.cols - 1 : 0);
  const int row = std::clamp(mask_.rows - 1 - int((z - z0_) / pixel_), 0,
                             mask_.rows > 0 ? mask_.rows - 1 : 0);
  return {col, row};
}

}  // namespace sf
