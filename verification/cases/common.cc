#include "verification/cases/common.h"

#include "io/scene_reader.h"
#include "verification/suite.h"

namespace stitchsim::cases {

SceneSpec LoadDataScene(const std::string& file) { return ReadScene(DataPath("scenes/" + file)); }

}  // namespace stitchsim::cases
