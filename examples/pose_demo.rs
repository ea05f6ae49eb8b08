//! A small tour of the pose math (std, host only): two poses, the ScLERP path
//! between them, the screw of the relative motion, and the seed paper's metric.
//!
//! Run with `cargo run --example pose_demo`.

use dqrrt::{DecoupledPath, Metric, Pose, Quat, ScrewPath, Vec3};

fn main() {
    // Start: at the origin, unrotated. Goal: 10 m along x, 2 m up, turned
    // 120 degrees about an axis tilted towards z.
    let axis = Vec3::new(0.2, 0.0, 1.0)
        .try_normalize()
        .unwrap_or(Vec3::new(0.0, 0.0, 1.0));
    let poses = (
        Pose::try_new(Vec3::new(0.0, 0.0, 0.0), Quat::IDENTITY),
        Pose::try_new(
            Vec3::new(10.0, 0.0, 2.0),
            Quat::from_axis_angle(axis, 120f64.to_radians()),
        ),
    );
    let (Some(start), Some(goal)) = poses else {
        eprintln!("invalid pose");
        return;
    };
    let (a, b) = (start.to_dual_quat(), goal.to_dual_quat());
    println!("start  t = {:?}", start.translation.to_array());
    println!("       q = {:?}", start.rotation.to_array());
    println!("goal   t = {:?}", goal.translation.to_array());
    println!("       q = {:?}", goal.rotation.to_array());

    let path = ScrewPath::new(a, b);
    let line = DecoupledPath::new(start, goal);
    println!();
    println!("    s   ScLERP translation              rotation angle   decoupled translation");
    for i in 0..=8 {
        let s = f64::from(i) / 8.0;
        let m = a.sclerp(b, s);
        let t = m.translation();
        let d = line.at(s).translation;
        println!(
            "  {s:5.3}  [{:7.3}, {:7.3}, {:7.3}]   {:6.2} deg        [{:7.3}, {:7.3}, {:7.3}]",
            t.x,
            t.y,
            t.z,
            start.rotation.angle_to(m.rotation()).to_degrees(),
            d.x,
            d.y,
            d.z
        );
    }

    let rel = a.relative_shortest(b);
    println!();
    match rel.screw(1e-3) {
        Some(sc) => {
            let point = sc.axis.cross(sc.moment);
            println!("screw of the relative motion (in the start frame):");
            println!(
                "  angle        {:.6} rad ({:.2} deg)",
                sc.angle,
                sc.angle.to_degrees()
            );
            println!("  displacement {:.6} m", sc.displacement);
            println!("  pitch        {:.6} m/rad", sc.displacement / sc.angle);
            println!("  axis         {:?}", sc.axis.to_array());
            println!("  moment       {:?}", sc.moment.to_array());
            println!(
                "  axis point   {:?} (closest to the start origin)",
                point.to_array()
            );
        }
        None => println!("relative rotation too small for a screw axis"),
    }
    println!(
        "helix length {:.6} m, straight line {:.6} m",
        path.translation_length(),
        line.translation_length()
    );

    let metric = Metric::new(1.0, 10.0);
    println!();
    println!("metric (w_t = 1, w_r = 10 per rad of half angle):");
    println!(
        "  translation term {:.6}",
        metric.translation_term(&start, &goal)
    );
    println!(
        "  rotation term    {:.6}",
        metric.rotation_term(&start, &goal)
    );
    println!("  distance         {:.6}", metric.distance(&start, &goal));
}
