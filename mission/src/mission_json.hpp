// mission.json (docs/mission.md): each strategy's document ("autoland-mission": the settings, the box, the
// exploration, the flight, the landing, the clusters, the mesh, the timing and the series u(t)) and, with
// --strategy both, the comparison that points to them ("autoland-mission-comparison"). Internal to autoland::mission.
#pragma once

#include "flight.hpp"
#include "page.hpp"

#include <autoland/mission/mission.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace autoland::mission {

struct World;

// The strategy's mission.json of a flight that has run.
nlohmann::ordered_json strategyToJson(const FlownStrategy& flown, const Flight& flight, const World& w, const MissionJob& job);
// The comparison's mission.json: each strategy and its own document (STRATEGY/mission.json).
nlohmann::ordered_json comparisonToJson(const std::vector<std::string>& strategies);
// "timing": the stages' wall time per frame, the replans, the landing's, the descent views and the collisions.
nlohmann::ordered_json timingToJson(const FlightTimers& timers, int frames, int descent_views, int collisions);

}  // namespace autoland::mission
