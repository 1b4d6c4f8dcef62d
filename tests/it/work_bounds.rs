//! Work that grew without bound on a small input (issue 21, class 6): each growth case of
//! the issue, through the binary, finishes or is refused within [`DEADLINE`] under a
//! watchdog ([`common::within_deadline`] kills it and fails the test). Not a measure of
//! speed: before the caps these ran for minutes or ran out of memory. Every input is
//! generated into a temporary folder.

use crate::common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Duration;

use common::mesh_fixtures::write_ur5_meshes;

/// The bound on each case (the figure for the 2-core machine).
const DEADLINE: Duration = Duration::from_secs(10);

/// `sgim ARGS` under the watchdog.
fn bounded(args: &[&std::ffi::OsStr], what: &str) -> std::process::Output {
    let mut command = common::command();
    command.args(args).env_remove("ROS_PACKAGE_PATH");
    common::within_deadline(command, DEADLINE, what)
}

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A refusal: non-zero exit, one line, no panic, holding every part of `expected`.
fn assert_refused(output: &std::process::Output, expected: &[&str]) {
    let message = stderr(output);
    assert!(
        !output.status.success(),
        "accepted: {message}{}",
        String::from_utf8_lossy(&output.stdout)
    );
    assert!(!message.contains("panicked"), "{message}");
    for part in expected {
        assert!(message.contains(part), "expected `{part}` in: {message}");
    }
}

/// A binary STL of `triangles` triangles whose vertices are all distinct points of a
/// sphere of `radius` metres (a Fibonacci lattice): every vertex lies on the hull.
fn write_sphere_stl(path: &Path, triangles: u32, radius: f64) {
    let mut file = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    file.write_all(&[0; 80]).unwrap();
    file.write_all(&triangles.to_le_bytes()).unwrap();
    let points = 3.0 * f64::from(triangles);
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let mut i = 0.0;
    for _ in 0..triangles {
        file.write_all(&[0; 12]).unwrap();
        for _ in 0..3 {
            let z = 1.0 - 2.0 * (i + 0.5) / points;
            let ring = (1.0 - z * z).sqrt();
            let angle = golden * i;
            for c in [ring * angle.cos(), ring * angle.sin(), z] {
                file.write_all(&((c * radius) as f32).to_le_bytes())
                    .unwrap();
            }
            i += 1.0;
        }
        file.write_all(&[0; 2]).unwrap();
    }
    file.flush().unwrap();
}

/// A scenario of an arm of its own URDF at `urdf` with `world` fields added.
fn arm_scenario(dir: &Path, urdf: &Path, world: &str) -> PathBuf {
    let path = dir.join("arm.ron");
    std::fs::write(
        &path,
        format!(
            "(name: \"bounded\", algorithm: \"random-policy\", episodes: 50, world: Arm(urdf: Some({:?}), {world}))",
            urdf.display()
        ),
    )
    .unwrap();
    path
}

#[test]
fn a_15_mb_stl_of_sphere_points_is_checked_within_the_deadline() {
    // The examples: `sgim check` of a 15 MB STL took 61 s, a 50 MB one was killed
    // after 900 s at 3.3 GB. The smaller keeps the watchdog's margin on a loaded machine
    // (the 50 MB one takes 2 s alone, docs/reliability.md).
    let dir = tempfile::tempdir().unwrap();
    let meshes = dir.path().join("packages/ur5_example/meshes");
    write_ur5_meshes(&meshes);
    // The UR5's last wrist box (0.04 x 0.03 x 0.04 m half extents) as a sphere inside it.
    let sphere = meshes.join("wrist_3.stl");
    write_sphere_stl(&sphere, 300_000, 0.03);
    assert!(std::fs::metadata(&sphere).unwrap().len() >= 15_000_000);
    let urdf = dir.path().join("ur5.urdf");
    std::fs::copy(
        Path::new(common::root()).join("assets/ur5_example/ur5.urdf"),
        &urdf,
    )
    .unwrap();
    let scenario = arm_scenario(
        dir.path(),
        &urdf,
        &format!(
            "package_paths: [{:?}], tip_link: \"tool0\", tip_offset: (0.0, 0.0, 0.10), start_posture_deg: [0.0, -90.0, 90.0, -90.0, -90.0, 0.0], table: (centre: (0.45, 0.10))",
            dir.path().join("packages").display()
        ),
    );
    let output = bounded(&["check".as_ref(), scenario.as_os_str()], "a 15 MB STL");
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(
        text.contains("mesh hulls: 7 (convex hulls of the collision meshes), 8 to "),
        "{text}"
    );
    // A mesh file above the size read is refused before it is read (a sparse file: its
    // length is all that is looked at).
    std::fs::File::options()
        .write(true)
        .open(&sphere)
        .unwrap()
        .set_len((64 << 20) + 1)
        .unwrap();
    let output = bounded(&["check".as_ref(), scenario.as_os_str()], "a 64 MiB STL");
    assert_refused(
        &output,
        &["wrist_3.stl`: it is larger than 64 MiB, the most read"],
    );
}

/// A URDF of a chain of `joints` revolute joints straight up, 0.1 m apart, with
/// `shapes_per_link` small boxes on each moving link.
fn chain_urdf(joints: usize, shapes_per_link: usize) -> String {
    let mut text =
        String::from("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"link_0\"/>\n");
    for i in 1..=joints {
        text.push_str(&format!("<link name=\"link_{i}\">"));
        for k in 0..shapes_per_link {
            let x = 0.03 * k as f64;
            text.push_str(&format!(
                "<collision><origin xyz=\"{x} 0 0.05\" rpy=\"0 0 0\"/><geometry><box size=\"0.02 0.02 0.02\"/></geometry></collision>"
            ));
        }
        text.push_str("</link>\n");
        let axis = if i % 2 == 0 { "0 1 0" } else { "1 0 0" };
        text.push_str(&format!(
            "<joint name=\"joint_{i}\" type=\"revolute\"><parent link=\"link_{}\"/><child link=\"link_{i}\"/><origin xyz=\"0 0 0.1\" rpy=\"0 0 0\"/><axis xyz=\"{axis}\"/><limit lower=\"-0.5\" upper=\"0.5\" velocity=\"1\" effort=\"1\"/></joint>\n",
            i - 1
        ));
    }
    text.push_str("</robot>\n");
    text
}

/// `sgim check` of a scenario on `urdf_text`, its tip the chain's last link.
fn check_chain(urdf_text: &str, joints: usize, what: &str) -> std::process::Output {
    let dir = tempfile::tempdir().unwrap();
    let urdf = dir.path().join("chain.urdf");
    std::fs::write(&urdf, urdf_text).unwrap();
    let posture = vec!["0.0"; joints].join(", ");
    let scenario = arm_scenario(
        dir.path(),
        &urdf,
        &format!("tip_link: \"link_{joints}\", start_posture_deg: [{posture}]"),
    );
    bounded(&["check".as_ref(), scenario.as_os_str()], what)
}

#[test]
fn a_10000_joint_urdf_is_refused_within_the_deadline_naming_the_cap() {
    // The example: no output in 600 s (the pair pruning is quadratic in shapes).
    // Refused on its elements, counted before the parser (which took 10 s and 2.8 GB to
    // read a 60 MB URDF before its links could be counted).
    let output = check_chain(&chain_urdf(10_000, 1), 10_000, "a 10,000-joint URDF");
    assert_refused(
        &output,
        &[
            "chain.urdf: 110002 elements; a URDF may have at most 100000",
            "arm.ron: world.urdf: ",
        ],
    );
    // Variants under the elements' cap: the links, the chain's moving joints and the
    // simulated shapes.
    let output = check_chain(&chain_urdf(1_500, 0), 1_500, "a 1,500-joint URDF");
    assert_refused(
        &output,
        &["chain.urdf: 1501 links; a URDF may have at most 1000"],
    );
    let output = check_chain(&chain_urdf(33, 1), 33, "a 33-joint chain");
    assert_refused(
        &output,
        &["the chain to `link_33` has 33 moving joints; at most 32 are simulated"],
    );
    let output = check_chain(&chain_urdf(8, 9), 8, "72 shapes");
    assert_refused(
        &output,
        &["the simulated links have 72 collision shapes; at most 64 are tested"],
    );
}

#[test]
fn an_arm_at_the_caps_is_checked_within_the_deadline() {
    // The largest arm the caps let through: 32 moving joints, 64 shapes.
    let output = check_chain(&chain_urdf(32, 2), 32, "32 joints and 64 shapes");
    assert!(output.status.success(), "{}", stderr(&output));
}

#[test]
fn a_urdf_of_many_unclosed_tags_is_refused_within_the_deadline() {
    // A million `<a` before one `/>`: the nesting count looked for the next `>` from each
    // (quadratic); now one pass counts them and refuses the elements.
    let text = format!("<robot name=\"r\">{}/></robot>", "<a ".repeat(1_000_000));
    let output = check_chain(&text, 1, "a million unclosed tags");
    assert_refused(
        &output,
        &["chain.urdf: 1000001 elements; a URDF may have at most 100000"],
    );
}

#[test]
fn seeds_beyond_the_bound_are_refused_within_the_deadline() {
    // The example: `--seeds 18446744073709551615 --plan` ran out of memory.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("experiment");
    let plan = |seeds: &str, extra: &[&str], what: &str| {
        let mut args: Vec<&std::ffi::OsStr> = vec![
            "experiment".as_ref(),
            "--plan".as_ref(),
            "--out".as_ref(),
            out.as_os_str(),
            "--seeds".as_ref(),
            seeds.as_ref(),
        ];
        args.extend(extra.iter().map(|a| std::ffi::OsStr::new(*a)));
        bounded(&args, what)
    };
    let output = plan("18446744073709551615", &[], "2^64 - 1 seeds");
    assert_refused(
        &output,
        &["--seeds: 18446744073709551615 seeds: an experiment may have at most 10000"],
    );
    // Seeds within their bound whose product with the rest is beyond the runs' bound.
    let output = plan(
        "10000",
        &[
            "--algorithms",
            "random-policy,sagg-riac,sgim-acts,sgim-pb,sgim-pb,sgim-pb",
            "--eval-mode",
            "both",
        ],
        "120,002 runs",
    );
    assert_refused(
        &output,
        &["--seeds: the plan would have 120002 runs", "at most 100000"],
    );
    // At the seeds' bound, the plan is made and printed (80,002 runs).
    let output = plan("10000", &["--eval-mode", "both"], "80,002 runs");
    assert!(output.status.success(), "{}", stderr(&output));
    assert_eq!(
        String::from_utf8_lossy(&output.stdout).lines().count(),
        80_002
    );
}

#[test]
fn episodes_beyond_the_bound_are_refused_within_the_deadline_naming_the_option() {
    let run = common::RunFolder::new();
    let mut command = run.run_command(["--episodes", "100000001"]);
    command.env_remove("ROS_PACKAGE_PATH");
    let output = common::within_deadline(command, DEADLINE, "sgim run --episodes");
    assert_refused(
        &output,
        &["--episodes 100000001: a run may have at most 100000000 episodes"],
    );
    assert!(!run.save.exists(), "nothing written");
    let output = bounded(
        &[
            "experiment".as_ref(),
            "--plan".as_ref(),
            "--out".as_ref(),
            run.dir.path().join("experiment").as_os_str(),
            "--episodes".as_ref(),
            "18446744073709551615".as_ref(),
        ],
        "sgim experiment --episodes",
    );
    assert_refused(&output, &["--episodes: 18446744073709551615 episodes"]);
    // A resume asked for more than a run may have.
    common::ok(run.run([
        &format!("{}/scenarios/quick.ron", common::root()),
        "--episodes",
        "5",
    ]));
    let output = bounded(
        &[
            "resume".as_ref(),
            run.save.as_os_str(),
            "--episodes".as_ref(),
            "18446744073709551615".as_ref(),
        ],
        "sgim resume --episodes",
    );
    assert_refused(
        &output,
        &["--episodes 18446744073709551615: with the 5 episodes saved"],
    );
}

#[test]
fn obstacles_and_package_folders_beyond_their_bounds_are_refused_naming_the_field() {
    // Each obstacle is tested at every step and in the 10,000 postures of the set-up.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("many.ron");
    let obstacle = "(centre: (0.5, -0.35, 0.1), half_extents: (0.01, 0.01, 0.01))";
    std::fs::write(
        &path,
        format!(
            "(name: \"many\", world: Arm(obstacles: [{}]))",
            vec![obstacle; 65].join(", ")
        ),
    )
    .unwrap();
    let output = bounded(&["check".as_ref(), path.as_os_str()], "65 obstacles");
    assert_refused(
        &output,
        &["many.ron", "65 obstacles: a scenario may have at most 64"],
    );
    // Every mesh name is looked up in each package folder.
    let folders = vec!["\"packages\""; 65].join(", ");
    std::fs::write(
        &path,
        format!("(name: \"many\", world: Arm(package_paths: [{folders}]))"),
    )
    .unwrap();
    let output = bounded(&["check".as_ref(), path.as_os_str()], "65 package paths");
    assert_refused(
        &output,
        &[
            "many.ron",
            "65 package paths: a scenario may have at most 64",
        ],
    );
}

#[test]
fn an_answer_beyond_the_bound_is_refused_before_the_run_naming_its_field() {
    // A pointing of N points runs 5N + 1 primitives; a script may hold millions.
    let run = common::RunFolder::new();
    let script = run.dir.path().join("long.ron");
    let points = vec!["(0.1, 0.1)"; 1_001].join(", ");
    std::fs::write(
        &script,
        format!("(actions: [(episode: 5, action: Inject(Pointing([{points}])))])"),
    )
    .unwrap();
    let quick = format!("{}/scenarios/quick.ron", common::root());
    let mut command = run.run_command([quick.as_str(), "--operator", script.to_str().unwrap()]);
    command.env_remove("ROS_PACKAGE_PATH");
    let output = common::within_deadline(command, DEADLINE, "a 1,001-point injection");
    assert_refused(
        &output,
        &[
            "long.ron",
            "actions[0].Inject",
            "1001 pointed points: an answer may have at most 1000",
        ],
    );
    assert!(!run.save.exists(), "nothing written");
}

#[test]
fn benchmark_sizes_beyond_their_bounds_are_refused_within_the_deadline() {
    // The world benchmark allocated every primitive and kept every posture visited.
    let most = u64::MAX.to_string();
    for (args, expected) in [
        (
            vec!["bench", "world", "--primitives", most.as_str()],
            "--primitives 18446744073709551615: the world benchmark keeps every posture it visits, so it runs at most 200000",
        ),
        (
            vec!["bench", "learner", "--episodes", most.as_str()],
            "--episodes 18446744073709551615: a run may have at most 100000000 episodes",
        ),
        (
            vec!["bench", "--episodes", most.as_str()],
            "--episodes 18446744073709551615",
        ),
        // Each repetition is a whole run of the scenario.
        (
            vec!["bench", "learner", "--repeat", "101"],
            "--repeat 101: the learner benchmark runs 1 to 100 times",
        ),
        (
            vec!["bench", "learner", "--repeat", "0"],
            "--repeat 0: the learner benchmark runs 1 to 100 times",
        ),
    ] {
        let args: Vec<&std::ffi::OsStr> = args.iter().map(std::ffi::OsStr::new).collect();
        let output = bounded(&args, expected);
        assert_refused(&output, &[expected]);
    }
}

#[test]
fn a_demonstration_file_that_is_a_fifo_or_too_large_is_refused_within_the_deadline() {
    // The demonstration sets were the one user's file read whole, without a cap: a FIFO
    // hung the run, a huge file filled the memory.
    use sgim::teacher::demo_generation::write_demo_sets;
    use sgim::teacher::embedded_demo_sets;
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("demos");
    write_demo_sets(&embedded_demo_sets().unwrap(), &folder).unwrap();
    let scenario = dir.path().join("own.ron");
    std::fs::write(
        &scenario,
        format!(
            "(name: \"own\", algorithm: \"sgim-acts\", episodes: 50, world: Arm(urdf: Some({:?}), demos: Some(\"demos\")))",
            Path::new(common::root()).join("assets/yumi_right_arm.urdf")
        ),
    )
    .unwrap();
    let set = folder.join("policy_teacher_1.ron");
    std::fs::remove_file(&set).unwrap();
    let made = std::process::Command::new("mkfifo")
        .arg(&set)
        .status()
        .unwrap();
    assert!(made.success());
    let run = common::RunFolder::new();
    let start = |what: &str| {
        let mut command = run.run_command([scenario.as_os_str()]);
        command.env_remove("ROS_PACKAGE_PATH");
        common::within_deadline(command, DEADLINE, what)
    };
    let output = start("a FIFO as demos");
    assert_refused(
        &output,
        &[
            "policy_teacher_1.ron: cannot read the demonstrations: it is not a regular file (a FIFO)",
        ],
    );
    std::fs::remove_file(&set).unwrap();
    std::fs::File::create(&set)
        .unwrap()
        .set_len((64 << 20) + 1)
        .unwrap();
    let output = start("a 64 MiB demo set");
    assert_refused(
        &output,
        &["policy_teacher_1.ron: cannot read the demonstrations: it is larger than 64 MiB"],
    );
    assert!(!run.save.exists(), "nothing written");
}

#[test]
fn an_exec_sample_beyond_the_bound_is_refused_naming_the_field() {
    // Every sampled point is a whole policy run at every exec evaluation: with a
    // 200,000-point benchmark, 1,000,000 (the old cap) ran 200,000 policies each time.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("sample.ron");
    let write = |sample: usize| {
        std::fs::write(
            &path,
            format!("(name: \"sample\", evaluation: (mode: \"exec\", exec_sample: {sample}))"),
        )
        .unwrap();
    };
    write(10_001);
    let output = bounded(&["check".as_ref(), path.as_os_str()], "exec_sample 10,001");
    assert_refused(
        &output,
        &[
            "sample.ron:1:",
            "evaluation.exec_sample 10001 is out of range: expected 1 to 10000 points per space",
        ],
    );
    // At the cap the built-in benchmark's largest space (10^4 points) is executed whole.
    write(10_000);
    common::ok(bounded(
        &["check".as_ref(), path.as_os_str()],
        "exec_sample 10,000",
    ));
}

#[test]
fn a_demonstration_set_beyond_the_bound_is_refused_within_the_deadline() {
    // The `teachers` reference replays every demonstration (its budget is their count)
    // and mimicry chooses among them; a 64 MiB file holds about a hundred thousand.
    use sgim::teacher::demo_folder::MAX_DEMONSTRATIONS;
    use sgim::teacher::demo_generation::write_demo_sets;
    use sgim::teacher::embedded_demo_sets;
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("demos");
    let mut sets = embedded_demo_sets().unwrap();
    let one = sets[1].demos[0].clone();
    sets[1].demos = vec![one; MAX_DEMONSTRATIONS + 1];
    write_demo_sets(&sets, &folder).unwrap();
    let scenario = dir.path().join("many.ron");
    std::fs::write(
        &scenario,
        "(name: \"many\", algorithm: \"sgim-acts\", episodes: 5, world: Arm(demos: Some(\"demos\")))",
    )
    .unwrap();
    let run = common::RunFolder::new();
    let start = |what: &str| {
        let mut command = run.run_command([scenario.as_os_str()]);
        command.env_remove("ROS_PACKAGE_PATH");
        common::within_deadline(command, DEADLINE, what)
    };
    let output = start("10,001 demonstrations");
    assert_refused(
        &output,
        &["policy_teacher_1.ron: holds 10001 demonstrations; a set may hold at most 10000"],
    );
    assert!(!run.save.exists(), "nothing written");
    // At the cap the set is read and checked, and the run made.
    sets[1].demos.truncate(MAX_DEMONSTRATIONS);
    write_demo_sets(&sets, &folder).unwrap();
    common::ok(start("10,000 demonstrations"));
    assert!(run.save.exists());
}

#[test]
fn a_ros_package_path_beyond_the_bound_is_refused_naming_the_variable() {
    // Each package:// mesh is looked up in every folder of the variable.
    use common::mesh_fixtures::write_box_stl;
    use sgim::math::Vector3;
    use sgim::world::mesh_path::MAX_ROS_PACKAGE_PATHS;
    use sgim::world::urdf::EMBEDDED_YUMI_URDF;
    let dir = tempfile::tempdir().unwrap();
    let hand = "<box size=\"0.084 0.07 0.094\"/>";
    assert!(EMBEDDED_YUMI_URDF.contains(hand));
    let urdf = dir.path().join("arm.urdf");
    std::fs::write(
        &urdf,
        EMBEDDED_YUMI_URDF.replace(
            hand,
            "<mesh filename=\"package://hand/hand.stl\" scale=\"0.084 0.07 0.094\"/>",
        ),
    )
    .unwrap();
    let packages = dir.path().join("packages");
    std::fs::create_dir_all(packages.join("hand")).unwrap();
    write_box_stl(&packages.join("hand/hand.stl"), Vector3::repeat(0.5));
    let scenario = arm_scenario(dir.path(), &urdf, "surface_z: -0.10, left_arm: true");
    // The package's folder last, after folders that are not there.
    let check = |folders: usize, what: &str| {
        let mut paths: Vec<PathBuf> = (1..folders)
            .map(|i| dir.path().join(format!("none/{i}")))
            .collect();
        paths.push(packages.clone());
        let mut command = common::command();
        command
            .args(["check".as_ref(), scenario.as_os_str()])
            .env("ROS_PACKAGE_PATH", std::env::join_paths(paths).unwrap());
        common::within_deadline(command, DEADLINE, what)
    };
    let output = check(MAX_ROS_PACKAGE_PATHS + 1, "1,001 package folders");
    assert_refused(
        &output,
        &["arm.urdf: ROS_PACKAGE_PATH lists 1001 folders; at most 1000 are searched"],
    );
    common::ok(check(MAX_ROS_PACKAGE_PATHS, "1,000 package folders"));
}
