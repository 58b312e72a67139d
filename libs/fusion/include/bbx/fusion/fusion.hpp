#pragma once
// Umbrella header of bbx::fusion.
#include <bbx/fusion/bbx_ahrs.hpp>
#include <bbx/fusion/compare.hpp>
#include <bbx/fusion/compare_csv.hpp>
#include <bbx/fusion/ecompass.hpp>
#include <bbx/fusion/euler.hpp>
#include <bbx/fusion/filter_runs.hpp>
#include <bbx/fusion/fuse.hpp>
#include <bbx/fusion/madgwick.hpp>
#include <bbx/fusion/mahony.hpp>
#include <bbx/fusion/orientation_csv.hpp>
#include <bbx/fusion/quaternion.hpp>
#include <bbx/fusion/remap.hpp>
#include <bbx/fusion/sample_period.hpp>
