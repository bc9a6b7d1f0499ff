// case_to_scene.h — the physical parameters of a case resolved into a Scene.
#pragma once

#include "../engine/scene.h"
#include "case.h"

namespace demv {

Scene make_scene(const Case& c);

}  // namespace demv
