#pragma once
// Runs StreamOptions' cycles on a head. Everything the head produces goes through a
// MessageObserver, so the same cycle feeds a node or a bag.

#include <functional>
#include <string>

#include "osr/ros/message_observer.hpp"
#include "osr/ros/stream_options.hpp"

namespace osr::ros {

// Streams until the head's clock has advanced by duration_s or `keep_going` returns false
// (checked between lines). `pose` gives the pan/roll (and standard tilt) of each cycle, so a
// node can turn the head on command. Returns the counts written.
StreamCounts stream_head(head::SensorHead& head, MessageObserver& observer,
                         const StreamOptions& options, const std::function<bool()>& keep_going = {},
                         const std::function<geometry::MotorAngles()>& pose = {});

}  // namespace osr::ros
