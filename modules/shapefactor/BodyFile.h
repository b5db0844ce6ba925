#pragma once
// Body files as the shape-factor model reads and writes them: one size
// definition for every command. A body file is measured at its carried girth
// levels with its carried landmarks, and sizes taken on the scan are read as
// they were taken; a morph is written with its own levels and landmarks. So
// `measure` of any body file reads what `process`, `morph`, `grade` and the
// Studio gave for that body (docs/measurements.md "One number per size").
#include "bodyfile/BodyFile.h"
#include "core/Landmarks.h"
#include "core/Measurements.h"
#include "measure/Measure.h"
#include "shapefactor/Model.h"

namespace sf::shapefactor {

// The model's landmarks (kLandmarkNames) from a body file's metadata; BadInput
// naming `file` when one is missing. Measured landmarks in the file (the user
// placed them by hand) come flagged manual and located.
Landmarks landmarksOf(const BodyFileMeta& meta, const std::string& file);
std::map<std::string, Vec3> landmarkMap(const Landmarks& landmarks);

// Every size of the body: measureMesh with the carried levels and landmarks,
// then the sizes the scan gave as they were taken.
// The body's density (process --density) replaces options.density.
Measurements measureBodyFile(const BodyFile& body, const std::string& file, MeasureOptions options = bodyMeshOptions());

// The morph in the model's body frame, with its levels and landmarks.
void writeMorphFile(const std::string& path, const Model& model, const MorphedBody& body);

}  // namespace sf::shapefactor
