// The plan's clock, in one unit for the whole plan. On a map in metres
// whose robots have speeds the clock runs in seconds: a robot spends
// coverage_cell_m / speed on each step and turn_time_s on each turn (a
// reversal is two turns, as the planner counts them), which sums to the
// robot's estimated_duration_s. Otherwise the clock counts steps, one cell
// a step for every robot.

function direction(from, to) {
  return [to[0] - from[0], to[1] - from[1]];
}

// Turns taken on arriving at path[i + 1]: 0 straight on, 1 for a quarter
// turn, 2 for a reversal.
function turns_at(path, i) {
  if (i < 1) return 0;
  const [a0, a1] = direction(path[i - 1], path[i]);
  const [b0, b1] = direction(path[i], path[i + 1]);
  if (a0 === b0 && a1 === b1) return 0;
  return a0 === -b0 && a1 === -b1 ? 2 : 1;
}

// The second each cell of the path is reached at.
function arrival_seconds(path, step_s, turn_s) {
  const times = [0];
  for (let i = 0; i + 1 < path.length; ++i) times.push(times[i] + step_s + turns_at(path, i) * turn_s);
  return times;
}

function speed_of(request_robot, frame_cell_m) {
  const speed = request_robot?.speed_m_per_s;
  return typeof speed === 'number' && speed > 0 && frame_cell_m > 0 ? speed : null;
}

// request: the request planned (its robots carry speed_m_per_s and
// turn_time_s); response: its plan.
export function make_timeline(request, response) {
  const robots = response?.robots ?? [];
  const cell_m = response?.map_frame?.coverage_cell_m;
  const given = request?.robots ?? [];
  const timed = robots.length > 0 && robots.every((_, i) => speed_of(given[i], cell_m) !== null);
  if (!timed) {
    const end = Math.max(0, ...robots.map((robot) => robot.path.length - 1));
    return {
      unit: 'step',
      end,
      step_of: (index, t) => Math.min(Math.floor(t), robots[index].path.length - 1),
      finish_of: (index) => robots[index].path.length - 1,
    };
  }
  const arrivals = robots.map((robot, i) => {
    const speed = speed_of(given[i], cell_m);
    return arrival_seconds(robot.path, cell_m / speed, Number(given[i].turn_time_s) || 0);
  });
  const finish_of = (index) => arrivals[index][arrivals[index].length - 1];
  return {
    unit: 's',
    end: Math.max(0, ...robots.map((_, i) => finish_of(i))),
    // The last cell reached by time t (binary search in the arrivals).
    step_of: (index, t) => {
      const times = arrivals[index];
      let low = 0;
      let high = times.length - 1;
      while (low < high) {
        const middle = Math.ceil((low + high) / 2);
        if (times[middle] <= t + 1e-9) low = middle;
        else high = middle - 1;
      }
      return low;
    },
    finish_of,
  };
}

// The robot (or robots, on a tie) that finishes last on this clock.
export function last_finishers(timeline, count) {
  let latest = -Infinity;
  for (let i = 0; i < count; ++i) latest = Math.max(latest, timeline.finish_of(i));
  const last = new Set();
  for (let i = 0; i < count; ++i) if (Math.abs(timeline.finish_of(i) - latest) < 1e-6) last.add(i);
  return last;
}
