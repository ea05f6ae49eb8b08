//! Pose-math demo (placeholder until the full demo lands).
fn main() {
    let a = dqrrt::UnitDualQuat::<f64>::IDENTITY;
    println!("{:?}", a.to_pose());
}
