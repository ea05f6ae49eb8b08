//! A second world plugged into the planner through the world interface
//! alone: the default scene's keep-out spheres plus one half-space (a wall
//! the chaser must stay behind), planned with `Planner::with_world`, every
//! path accepted by the independent checker with both constraints, and the
//! wall shown to bind (the same seeds without it grow nodes beyond it).

#[path = "common/checker.rs"]
mod checker;
#[path = "../examples/common/scenario.rs"]
mod scenario;

use checker::{Expect, Spec, check_path};
use dqrrt::world::sampled_edge_free;
use dqrrt::{
    Clearance, ConfigError, EdgeQuery, Limits, Linear, Node, Planner, Pose, Problem, Scope,
    SphereWorld, Steering, Vec3, World,
};
use scenario::Scenario;

/// Keep-out spheres, and the half-space `normal . t < offset` (unit normal).
struct Walled<'a> {
    spheres: SphereWorld<'a, f64>,
    normal: Vec3<f64>,
    offset: f64,
}

impl Walled<'_> {
    /// Signed distance (m) of the translation to the wall, positive inside.
    fn wall_clearance(&self, p: &Pose<f64>) -> f64 {
        self.offset - self.normal.dot(p.translation)
    }

    fn wall(&self, p: &Pose<f64>) -> Clearance<f64> {
        Clearance {
            translation: self.wall_clearance(p),
            rotation: f64::INFINITY,
        }
    }
}

impl World<f64> for Walled<'_> {
    fn validate(&self, limits: &Limits<f64>) -> Result<(), ConfigError> {
        self.spheres.validate(limits)?;
        if (self.normal.norm() - 1.0).abs() < 1e-12 && self.offset.is_finite() {
            Ok(())
        } else {
            Err(ConfigError::KeepOutInvalid)
        }
    }

    fn is_valid(&self, pose: &Pose<f64>) -> bool {
        self.spheres.is_valid(pose) && self.wall_clearance(pose) > 0.0
    }

    fn clearance(&self, pose: &Pose<f64>) -> Clearance<f64> {
        self.spheres.clearance(pose).min(self.wall(pose))
    }

    fn prepare(&mut self, limits: &Limits<f64>, center: &Pose<f64>, reach: f64) {
        self.spheres.prepare(limits, center, reach);
    }

    fn pose_free(&self, limits: &Limits<f64>, pose: &Pose<f64>, scope: Scope) -> bool {
        self.spheres.pose_free(limits, pose, scope) && self.wall_clearance(pose) > limits.margin()
    }

    fn edge_free(&self, limits: &Limits<f64>, edge: &EdgeQuery<'_, f64>) -> bool {
        // the spheres' fast check, then the wall by the sampled check
        self.spheres.edge_free(limits, edge) && sampled_edge_free(limits, edge, |p| self.wall(p))
    }
}

/// The wall `x - y < 10` (start and goal lie on `x = y`).
fn walled(spheres: &[dqrrt::Sphere<f64>]) -> Walled<'_> {
    let s = core::f64::consts::FRAC_1_SQRT_2;
    Walled {
        spheres: SphereWorld::new(spheres),
        normal: Vec3::new(s, -s, 0.0),
        offset: 10.0 * s,
    }
}

fn problem<'a>(s: &Scenario, keep_out: &'a [dqrrt::Sphere<f64>]) -> Problem<'a, f64> {
    let (bounds, start, goal, goal_tolerance) = s.parts::<f64>();
    Problem {
        bounds,
        start,
        goal,
        goal_tolerance,
        keep_out,
    }
}

/// Nodes of a tree beyond the wall.
fn beyond(w: &Walled<'_>, nodes: &[Node<f64>]) -> usize {
    nodes
        .iter()
        .filter(|n| !(w.wall_clearance(n.pose()) > 0.0))
        .count()
}

#[test]
fn a_walled_world_plans_paths_the_checker_accepts() {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let cap = s.planner.max_nodes;
    for steering in [Steering::Screw, Steering::Decoupled] {
        for seed in 1..=3 {
            let config = s.config::<f64>(steering, seed);
            let mut nodes = vec![Node::EMPTY; cap];
            let mut p = Planner::<f64, Linear, 64, Walled<'_>>::with_world(
                problem(&s, &[]),
                config,
                &mut nodes,
                Linear,
                walled(&zones),
            )
            .unwrap_or_else(|e| panic!("{steering:?} seed {seed}: {e}"));
            let progress = p.run(s.planner.max_iterations);
            assert!(progress.solved, "{steering:?} seed {seed}: unsolved");
            assert_eq!(beyond(p.world(), p.nodes()), 0, "a node beyond the wall");
            let mut path = vec![Pose::IDENTITY; p.path_len().unwrap_or(0)];
            let n = p.path(&mut path).unwrap_or_else(|e| panic!("{e}"));
            let mut spec = Spec::new(&problem(&s, &zones), &config);
            spec.half_spaces.push((
                [p.world().normal.x, p.world().normal.y, 0.0],
                p.world().offset,
            ));
            let rep = check_path(
                &spec,
                &path[..n],
                Expect {
                    cost: progress.best_cost.is_finite().then_some(progress.best_cost),
                    reaches_goal: true,
                },
            )
            .unwrap_or_else(|e| panic!("{steering:?} seed {seed}: {e}"));
            assert!(rep.min_clearance > 0.0 && rep.samples > n);

            // the wall binds: the sphere world alone grows nodes beyond it
            let mut free_nodes = vec![Node::EMPTY; cap];
            let mut open =
                Planner::<f64, Linear>::new(problem(&s, &zones), config, &mut free_nodes, Linear)
                    .unwrap_or_else(|e| panic!("{e}"));
            // the whole explored tree: pruning would keep only the promising part
            open.set_pruning(false);
            open.run(s.planner.max_iterations);
            assert!(
                beyond(p.world(), open.nodes()) > 100,
                "{steering:?} seed {seed}: the wall does not bind"
            );
        }
    }
}

#[test]
fn a_custom_world_holds_every_constraint() {
    let s = Scenario::default_scenario();
    let zones = s.spheres::<f64>();
    let config = s.config::<f64>(Steering::Screw, 1);
    let mut nodes = vec![Node::EMPTY; 16];
    // zones in the problem beside a world that holds them: refused, untouched
    let r = Planner::<f64, Linear, 64, Walled<'_>>::with_world(
        problem(&s, &zones),
        config,
        &mut nodes,
        Linear,
        walled(&zones),
    );
    assert_eq!(r.err(), Some(ConfigError::KeepOutInvalid));
    assert!(nodes.iter().all(|n| *n == Node::EMPTY), "nodes written");
    // a start behind the wall is in collision, by the world's own test
    let mut behind = problem(&s, &[]);
    behind.start.translation = Vec3::new(60.0, 5.0, 5.0);
    let r = Planner::<f64, Linear, 64, Walled<'_>>::with_world(
        behind,
        config,
        &mut nodes,
        Linear,
        walled(&zones),
    );
    assert_eq!(r.err(), Some(ConfigError::StartInCollision));
    // the world's own inputs are validated
    let mut bad = walled(&zones);
    bad.normal = Vec3::new(2.0, 0.0, 0.0);
    let r = Planner::<f64, Linear, 64, Walled<'_>>::with_world(
        problem(&s, &[]),
        config,
        &mut nodes,
        Linear,
        bad,
    );
    assert_eq!(r.err(), Some(ConfigError::KeepOutInvalid));
}
