#pragma once
// All eight atoms of the paper: EvaluateAtom(params, p) overloads, one file each.
#include "common/field/atoms/attract_circle.hpp"
#include "common/field/atoms/attract_line.hpp"
#include "common/field/atoms/attract_point_long.hpp"
#include "common/field/atoms/attract_point_short.hpp"
#include "common/field/atoms/circular.hpp"
#include "common/field/atoms/go_x.hpp"
#include "common/field/atoms/repel_line.hpp"
#include "common/field/atoms/repel_point.hpp"
