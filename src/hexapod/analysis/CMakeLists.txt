# analysis: the named metrics with units, the requirement set and the check against it.
hexapod_layer(
  analysis
  SOURCES analysis.cpp
          check.cpp
          design_analysis.cpp
          elastic.cpp
          geometry_checks.cpp
          note_method.cpp
          note_values.cpp
          placement_limits.cpp
          range_of_motion.cpp
          reference_pose.cpp
          requirements.cpp
          ring_loads.cpp
          series.cpp
          step_rounding_statistics.cpp
          whole_steps.cpp
  PUBLIC hexapod::core)
