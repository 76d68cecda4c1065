//! A coarse route to the goal around the predicted occupancy: the way the reference follows
//! beyond what the plan can see.
//!
//! The plan looks a few seconds ahead and its cost-to-go values the heading towards a point on
//! the way, not the people in between. Where the straight way to the goal is shut (people who
//! stand at their goals, a pair too close to pass between), every plan stops in front of them:
//! moving on costs more within the horizon than waiting. A route through the occupancy the
//! navigator predicts lets the reference lead around them. The navigator takes it from a period
//! whose plan stops short of the goal until the route is the straight way again: where the
//! plan makes its way, the straight reference does better (docs/results/route.md).
//!
//! The search is Dijkstra's over a square grid about the robot (8-connected), with time: a
//! cell reached along a path of length s (not its cost) is reached at s / v, v the goal's
//! speed, and is
//! occupied when the robot's disc there meets an obstacle's box at that time, the box at the
//! plan's step nearest after it, or beyond the plan's end the last box moved on at its last
//! step's velocity (a standing person stays, a walking one walks on). Leaving an occupied cell
//! costs [`RouteSettings::occupied_cost`] times its length, so the search still returns a way
//! when every way is shut, through the fewest occupied cells. A goal outside the grid is
//! reached from the grid's border, at the straight distance from there. The grid path is then
//! pulled straight (a corner is dropped when the segment past it crosses no occupied cell), so
//! that in free space the route is the straight line and the reference is as without it.

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::{InvalidSetting, chance::InflatedObstacle};

/// Settings of the coarse route of [`Navigator::step_to_goal`](super::Navigator::step_to_goal).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RouteSettings {
    /// Side of a grid cell \[m\] (default 0.2).
    pub cell: f64,
    /// Half the side of the square searched about the robot \[m\] (default 6).
    pub reach: f64,
    /// Cost of a metre through occupied cells, in metres of free way (default 20).
    pub occupied_cost: f64,
}

impl Default for RouteSettings {
    fn default() -> Self {
        Self {
            cell: 0.2,
            reach: 6.0,
            occupied_cost: 20.0,
        }
    }
}

/// Cells per side of the grid at most: bounds a search's cost whatever the settings.
const MAX_CELLS_PER_SIDE: usize = 201;

impl RouteSettings {
    /// Checks the fields, naming them bare (the caller nests them).
    ///
    /// # Errors
    /// [`InvalidSetting`] for a cell or reach that is not finite and > 0, a reach of more than
    /// 100 cells, or an occupied cost that is not finite and >= 0.
    pub fn validate(&self) -> Result<(), InvalidSetting> {
        if !(self.cell.is_finite() && self.cell > 0.0) {
            return Err(InvalidSetting::new(
                "cell",
                self.cell,
                "must be finite and > 0",
            ));
        }
        let most = self.cell * ((MAX_CELLS_PER_SIDE - 1) / 2) as f64;
        if !(self.reach.is_finite() && self.reach > 0.0 && self.reach <= most) {
            return Err(InvalidSetting::new(
                "reach",
                self.reach,
                format!("must be > 0 and at most 100 cells ({most} m)"),
            ));
        }
        if !(self.occupied_cost.is_finite() && self.occupied_cost >= 0.0) {
            return Err(InvalidSetting::new(
                "occupied_cost",
                self.occupied_cost,
                "must be finite and >= 0",
            ));
        }
        Ok(())
    }
}

/// What the route is searched through.
pub(crate) struct Occupancy<'a> {
    /// Every obstacle's boxes at the plan's steps.
    pub obstacles: &'a [InflatedObstacle],
    /// The times of the plan's steps from now \[s\], increasing.
    pub step_times: &'a [f64],
    /// The radius of the robot's disc \[m\].
    pub robot_radius: f64,
}

impl Occupancy<'_> {
    /// Whether the robot's disc at `p` meets a box at `time` seconds from now: the box of the
    /// plan's first step at or after it, or beyond the plan's end its last box moved on at its
    /// last step's velocity.
    fn occupied(&self, p: Vector2<f64>, time: f64) -> bool {
        let times = self.step_times;
        let Some(&last_time) = times.last() else {
            return false;
        };
        let i = times.partition_point(|&t| t < time).min(times.len() - 1);
        self.obstacles.iter().any(|o| {
            let (Some(&center), Some(&half)) = (o.centers.get(i), o.half_widths.get(i)) else {
                return false;
            };
            let mut center = center;
            if time > last_time && i >= 1 {
                let dt = times[i] - times[i - 1];
                if dt > 0.0 {
                    center += (o.centers[i] - o.centers[i - 1]) * ((time - last_time) / dt);
                }
            }
            let gap = ((p - center).abs() - half).sup(&Vector2::zeros());
            gap.norm() < o.radius + self.robot_radius
        })
    }
}

/// The corners of the coarse route from `start` to `goal` at `speed`, the goal excluded: empty
/// when the straight way is the route.
pub(crate) fn route(
    settings: &RouteSettings,
    start: Vector2<f64>,
    goal: Vector2<f64>,
    speed: f64,
    occupancy: &Occupancy<'_>,
) -> Vec<Vector2<f64>> {
    let grid = Grid::about(start, settings);
    let search = grid.search(goal, speed, settings.occupied_cost, occupancy);
    let Some(end) = search.end else {
        return Vec::new();
    };
    let mut cells = vec![end];
    while let Some(&c) = cells.last()
        && let Some(p) = search.parent[c]
    {
        cells.push(p);
    }
    cells.reverse();
    // Pulled straight: from each kept corner, the farthest later cell (or the goal) in sight.
    let mut corners = Vec::new();
    let mut from = grid.center(cells[0]);
    let mut k = 0;
    while k + 1 < cells.len() {
        if grid.clear(from, goal, &search.occupied) {
            break;
        }
        let next = (k + 1..cells.len())
            .rev()
            .find(|&j| grid.clear(from, grid.center(cells[j]), &search.occupied))
            .unwrap_or(k + 1);
        if next == cells.len() - 1 && grid.contains(goal) {
            break;
        }
        from = grid.center(cells[next]);
        corners.push(from);
        k = next;
    }
    corners
}

/// The square grid of (2k + 1)² cells centred on the robot.
struct Grid {
    origin: Vector2<f64>,
    cell: f64,
    side: usize,
}

/// Dijkstra's result: each cell's parent and whether it was occupied when reached, and the
/// cell where the route leaves the grid (or reaches the goal).
struct Search {
    parent: Vec<Option<usize>>,
    occupied: Vec<bool>,
    end: Option<usize>,
}

impl Grid {
    fn about(start: Vector2<f64>, settings: &RouteSettings) -> Self {
        let k = (settings.reach / settings.cell).ceil() as usize;
        let k = k.min((MAX_CELLS_PER_SIDE - 1) / 2);
        Self {
            origin: start - Vector2::repeat(k as f64 * settings.cell),
            cell: settings.cell,
            side: 2 * k + 1,
        }
    }

    fn center(&self, c: usize) -> Vector2<f64> {
        self.origin + Vector2::new((c % self.side) as f64, (c / self.side) as f64) * self.cell
    }

    /// The cell holding `p`, if the grid does.
    fn cell_of(&self, p: Vector2<f64>) -> Option<usize> {
        let q = (p - self.origin) / self.cell;
        let (x, y) = (q.x.round(), q.y.round());
        let n = self.side as f64;
        (x >= 0.0 && y >= 0.0 && x < n && y < n).then(|| y as usize * self.side + x as usize)
    }

    fn contains(&self, p: Vector2<f64>) -> bool {
        self.cell_of(p).is_some()
    }

    fn on_border(&self, c: usize) -> bool {
        let (x, y) = (c % self.side, c / self.side);
        x == 0 || y == 0 || x + 1 == self.side || y + 1 == self.side
    }

    /// Whether the segment from `a` to `b` (clipped to the grid) crosses no occupied cell but
    /// the start's.
    fn clear(&self, a: Vector2<f64>, b: Vector2<f64>, occupied: &[bool]) -> bool {
        let samples = ((b - a).norm() / (0.5 * self.cell)).ceil().max(1.0) as usize;
        let start = self.cell_of(a);
        (1..=samples).all(|s| {
            let p = a + (b - a) * (s as f64 / samples as f64);
            self.cell_of(p)
                .is_none_or(|c| Some(c) == start || !occupied[c])
        })
    }

    fn search(
        &self,
        goal: Vector2<f64>,
        speed: f64,
        occupied_cost: f64,
        occupancy: &Occupancy<'_>,
    ) -> Search {
        use std::{cmp::Reverse, collections::BinaryHeap};
        let n = self.side * self.side;
        let start = (self.side / 2) * self.side + self.side / 2;
        let goal_cell = self.cell_of(goal);
        let mut cost = vec![f64::INFINITY; n];
        // The path's length, for the time it reaches a cell (the cost also prices occupancy).
        let mut length = vec![0.0; n];
        let mut parent = vec![None; n];
        let mut occupied = vec![false; n];
        let mut done = vec![false; n];
        let mut best: Option<(f64, usize)> = None;
        let mut heap = BinaryHeap::new();
        cost[start] = 0.0;
        heap.push((Reverse(OrderedLength(0.0)), start));
        while let Some((Reverse(OrderedLength(s)), c)) = heap.pop() {
            if done[c] {
                continue;
            }
            done[c] = true;
            let p = self.center(c);
            // The way beyond: from the goal's cell, or from the border to a goal outside.
            let exit = match goal_cell {
                Some(g) => (g == c).then_some(0.0),
                None => self.on_border(c).then(|| (goal - p).norm()),
            };
            if let Some(e) = exit
                && best.is_none_or(|(b, _)| s + e < b)
            {
                best = Some((s + e, c));
            }
            if best.is_some_and(|(b, _)| s >= b) {
                break;
            }
            occupied[c] = c != start && occupancy.occupied(p, length[c] / speed);
            let factor = if occupied[c] {
                1.0 + occupied_cost
            } else {
                1.0
            };
            let (x, y) = ((c % self.side) as isize, (c / self.side) as isize);
            for (dx, dy) in NEIGHBOURS {
                let (nx, ny) = (x + dx, y + dy);
                if nx < 0 || ny < 0 || nx >= self.side as isize || ny >= self.side as isize {
                    continue;
                }
                let m = ny as usize * self.side + nx as usize;
                let step = if dx != 0 && dy != 0 {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                } * self.cell;
                if s + step * factor < cost[m] {
                    cost[m] = s + step * factor;
                    length[m] = length[c] + step;
                    parent[m] = Some(c);
                    heap.push((Reverse(OrderedLength(cost[m])), m));
                }
            }
        }
        Search {
            parent,
            occupied,
            end: best.map(|(_, c)| c),
        }
    }
}

const NEIGHBOURS: [(isize, isize); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

/// A path length for the heap: lengths are finite and never NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
struct OrderedLength(f64);

impl Eq for OrderedLength {}

impl PartialOrd for OrderedLength {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for OrderedLength {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Plan steps every 0.2 s up to 3 s, as the pedestrian preset's coarse ones.
    fn step_times() -> Vec<f64> {
        (1..=15).map(|i| 0.2 * i as f64).collect()
    }

    /// A person standing at `at` (radius 0.3 m, box half-width 0.1 m) at every step.
    fn standing(at: Vector2<f64>) -> InflatedObstacle {
        InflatedObstacle {
            centers: vec![at; 15],
            half_widths: vec![Vector2::repeat(0.1); 15],
            radius: 0.3,
        }
    }

    fn route_among(obstacles: &[InflatedObstacle], goal: Vector2<f64>) -> Vec<Vector2<f64>> {
        let times = step_times();
        let occupancy = Occupancy {
            obstacles,
            step_times: &times,
            robot_radius: 0.3,
        };
        route(
            &RouteSettings::default(),
            Vector2::zeros(),
            goal,
            1.0,
            &occupancy,
        )
    }

    /// The least distance from the polyline to `p`.
    fn distance_to_way(way: &[Vector2<f64>], p: Vector2<f64>) -> f64 {
        way.windows(2)
            .map(|w| {
                let (a, b) = (w[0], w[1]);
                let t = ((p - a).dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
                (a + (b - a) * t - p).norm()
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn in_free_space_the_route_is_the_straight_way() {
        assert!(route_among(&[], Vector2::new(4.0, 1.0)).is_empty());
        // A goal beyond the grid, and people well off the way.
        let aside = [
            standing(Vector2::new(2.0, 3.0)),
            standing(Vector2::new(5.0, -2.0)),
        ];
        assert!(route_among(&aside, Vector2::new(30.0, 0.0)).is_empty());
    }

    #[test]
    fn two_people_too_close_to_pass_between_are_gone_around() {
        // A gap of 0.5 m between their discs: the 0.6 m robot cannot pass.
        let pair = [
            standing(Vector2::new(2.0, 0.4)),
            standing(Vector2::new(2.0, -0.4)),
        ];
        let goal = Vector2::new(4.0, 0.0);
        let corners = route_among(&pair, goal);
        assert!(!corners.is_empty(), "the straight way is shut");
        let mut way = vec![Vector2::zeros()];
        way.extend(&corners);
        way.push(goal);
        for person in &pair {
            let clearance = distance_to_way(&way, person.centers[0]) - 0.3 - 0.3;
            assert!(
                clearance > 0.0,
                "the route passes {clearance} m from a person"
            );
        }
    }

    #[test]
    fn a_person_who_will_have_crossed_does_not_bend_the_route_but_one_arriving_does() {
        let goal = Vector2::new(4.0, 0.0);
        // Walking across the way at 2 m/s, on it at 2 m ahead now: gone when the robot gets
        // there at 1 m/s, 2 s from now.
        let times = step_times();
        let crossing = |offset: f64| InflatedObstacle {
            centers: times
                .iter()
                .map(|t| Vector2::new(2.0, offset + 2.0 * t))
                .collect(),
            half_widths: vec![Vector2::repeat(0.1); 15],
            radius: 0.3,
        };
        assert!(route_among(&[crossing(0.0)], goal).is_empty());
        // The same walker 4 m to the side now: on the way as the robot gets there.
        assert!(!route_among(&[crossing(-4.0)], goal).is_empty());
    }

    #[test]
    fn beyond_the_plans_end_a_walker_walks_on() {
        // At 1 m/s along y, 1 m short of the way at the plan's end (3 s): on it at 4 s, when
        // the robot reaches x = 4.
        let walker = InflatedObstacle {
            centers: step_times()
                .iter()
                .map(|t| Vector2::new(4.0, t - 4.0))
                .collect(),
            half_widths: vec![Vector2::repeat(0.1); 15],
            radius: 0.3,
        };
        assert!(!route_among(&[walker], Vector2::new(6.0, 0.0)).is_empty());
    }

    #[test]
    fn a_robot_walled_in_still_gets_a_route() {
        let ring: Vec<_> = (0..16)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 16.0;
                standing(Vector2::new(a.cos(), a.sin()) * 1.5)
            })
            .collect();
        let corners = route_among(&ring, Vector2::new(4.0, 0.0));
        assert!(corners.iter().all(|c| c.iter().all(|v| v.is_finite())));
    }

    #[test]
    fn settings_are_checked_by_name() {
        let bad = |f: fn(&mut RouteSettings)| {
            let mut s = RouteSettings::default();
            f(&mut s);
            s.validate().unwrap_err().field
        };
        assert_eq!(bad(|s| s.cell = 0.0), "cell");
        assert_eq!(bad(|s| s.reach = f64::NAN), "reach");
        assert_eq!(bad(|s| s.reach = 1e3), "reach");
        assert_eq!(bad(|s| s.occupied_cost = -1.0), "occupied_cost");
        assert!(RouteSettings::default().validate().is_ok());
    }
}
