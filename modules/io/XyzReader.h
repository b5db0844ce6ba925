#pragma once
// Plain-text point lists (.xyz, .csv, .txt): "x y z" per line, separated by
// spaces, tabs, commas or semicolons; further columns are ignored; '#' starts a
// comment; one header line of non-numbers before the first point is allowed.
#include "core/PointCloud.h"
#include "io/FileBuffer.h"
#include "io/ReadOptions.h"

namespace sf::io {

PointCloud parseXyz(const FileBuffer& file, const ReadOptions& opts);

}  // namespace sf::io
