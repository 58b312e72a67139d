#pragma once
// Umbrella header of bbx::fusion.
#include <bbx/fusion/ecompass.hpp>
#include <bbx/fusion/euler.hpp>
#include <bbx/fusion/fuse.hpp>
#include <bbx/fusion/madgwick.hpp>
#include <bbx/fusion/orientation_csv.hpp>
#include <bbx/fusion/quaternion.hpp>
#include <bbx/fusion/remap.hpp>
#include <bbx/fusion/sample_period.hpp>
