#include "phantom/PhantomSizes.h"
#include "core/Error.h"
#include <string>

namespace sf {
namespace {
void requireRange(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throwBadUsage(std::string("phantom ") + name + " " + std::to_string(value) +
                      " mm is outside " + std::to_string(int(lo)) + ".." + std::to_string(int(hi)),
                  "give adult female sizes in millimetres");
}
}  // namespace

void validatePhantomSizes(const PhantomSizes& s) {
  requireRange("stature", s.stature, 1300, 2000);
  requireRange("bust", s.bust, 600, 1500);
  requireRange("underbust", s.underbust, 550, 1400);
  requireRange("waist", s.waist, 450, 1400);
  requireRange("hip", s.hip, 650, 1600);
  if (s.underbust < s.waist)
    throwBadUsage("phantom waist exceeds underbust",
                  "the waist is the smallest girth between hip and bust, so waist <= underbust");
  if (s.bust < s.underbust + 30)
    throwBadUsage("phantom bust must exceed underbust by at least 30 mm");
  if (s.hip < s.waist + 30) throwBadUsage("phantom hip must exceed waist by at least 30 mm");
}

}  // namespace sf
