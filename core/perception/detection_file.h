// A detection as the run log keeps it with each decision's frame: the scene file format
// (model/scene_file.h) of the detected stacks, each item carrying what the detector measured
// ("confidence", "variant_confidence", "radius", "visible_length", "grasp_point": [x, y, z]) and
// the document the unexplained blobs ("unexplained": [{"centre": [x, y], "top", "area",
// "description"}]); table frame, metres.
//
// Reading does not apply the scene file's placement checks: a detection of a real table may hold
// what no scene file may (two stacks overlapping), and must still be shown as it was seen.
#pragma once

#include <string>
#include <string_view>

#include "perception/item_detector.h"

namespace busboy {

// A dish's model is written by its name in `dims` (when `dims` has several of its kind) and, for
// any but the first, by its index ("model_index"), which reading prefers: a log read without its
// cell keeps every dish's model.
std::string detectionToText(const Detection& detection,
                            const TablewareDimensions& dims = defaultCell().tableware);
// Throws SceneError naming `source` and the field that is missing or wrong.
Detection detectionFromText(std::string_view text, std::string_view source,
                            const TablewareDimensions& dims = defaultCell().tableware);

}  // namespace busboy
