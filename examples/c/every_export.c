/*
 * Calls every function of the dqrrt C API, in both precisions, and checks
 * the statuses of a short plan, of a plan with a chaser body and a keep-out
 * ellipsoid, of a plan under a corridor and cones, and of a few misuses. Its main job is the link-time no-panic
 * proof (.ci/capi.sh): linked with --gc-sections against a library built
 * with the `no-panic-proof` feature, it only links if no exported function
 * can reach the panic handler. Exit status 0 when every check holds.
 *
 * The float planner and its path buffer come from malloc (uninitialised),
 * so that valgrind reports any read of memory the library did not write;
 * so do the float trajectory calls' edge, sample, effort and impulse
 * buffers.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dqrrt.h"
#include "default_scenario.h"

#define NODES 2000u
#define BLOCK_BYTES (168u * 1024u)
#define CHUNK 250u
#define MAX_ITERATIONS 4000u

/* A bus and two solar-array wings along the body y axis (body frame, m),
 * as in scenarios/body-multi-obstacle-3d.json, and a turned ellipsoid. */
#define BODY_COUNT 3u
static const dqrrt_sphere BODY[BODY_COUNT] = {
    {{0.0, 0.0, 0.0}, 1.2},
    {{0.0, 3.0, 0.0}, 0.8},
    {{0.0, -3.0, 0.0}, 0.8},
};
static const dqrrt_ellipsoid ELLIPSOID = {{30.0, 30.0, 30.0}, {10.0, 4.0, 4.0}, {0.9396926, 0.2418448, 0.2418448, 0.0}};

static uint64_t block64[BLOCK_BYTES / sizeof(uint64_t)];
static dqrrt_pose path64[256];
static int failures = 0;

static void expect(const char *what, dqrrt_status got, dqrrt_status want) {
    if (got != want) {
        fprintf(stderr, "every_export: %s returned %s, expected %s\n", what, dqrrt_status_name(got),
                dqrrt_status_name(want));
        failures++;
    }
}

static void check(const char *what, int ok) {
    if (!ok) {
        fprintf(stderr, "every_export: %s does not hold\n", what);
        failures++;
    }
}

static void to_f32_pose(const dqrrt_pose *in, dqrrt_pose_f32 *out) {
    int i;
    for (i = 0; i < 3; i++) {
        out->position[i] = (float)in->position[i];
    }
    for (i = 0; i < 4; i++) {
        out->orientation[i] = (float)in->orientation[i];
    }
}

/* The trajectory calls in double precision on a planned path: time it,
 * count and take its samples (with and without an orbit), a state, its
 * effort and CW reference, the stand-alone CW calls, and a few misuses. */
static void trajectory_double(const dqrrt_pose *path, size_t n) {
    static dqrrt_edge_timing edges[256];
    static dqrrt_sample rows[4096];
    static dqrrt_edge_effort efforts[256];
    static dqrrt_two_impulse impulses[256];
    dqrrt_rate_limits limits;
    dqrrt_orbit orbit;
    dqrrt_orbit other;
    dqrrt_sample at;
    dqrrt_effort effort;
    dqrrt_cw_state from = {{10.0, -20.0, 5.0}, {0.0, 0.0, 0.0}};
    dqrrt_cw_state to = {{-30.0, 40.0, 2.0}, {0.0, 0.0, 0.0}};
    dqrrt_cw_state later;
    dqrrt_two_impulse transfer;
    double duration = -1.0;
    double reference = -1.0;
    size_t count = 0;
    size_t written = 0;
    size_t index = SIZE_MAX;
    const uint32_t screw = DQRRT_STEERING_SCREW;

    expect("rate_limits_default", dqrrt_rate_limits_default(&limits), DQRRT_STATUS_OK);
    expect("rate_limits_validate", dqrrt_rate_limits_validate(&limits), DQRRT_STATUS_OK);
    expect("orbit_at_altitude", dqrrt_orbit_at_altitude(400e3, &orbit), DQRRT_STATUS_OK);
    check("400 km: n = 1.1314e-3 rad/s", fabs(orbit.mean_motion - 1.1314e-3) < 1e-7);
    expect("orbit_init", dqrrt_orbit_init(orbit.mean_motion, &other), DQRRT_STATUS_OK);
    check("the same orbit", other.mean_motion == orbit.mean_motion);
    expect("trajectory_time", dqrrt_trajectory_time(path, n, screw, &limits, edges, 256, &duration, &index),
           DQRRT_STATUS_OK);
    check("duration is the last edge's end",
          duration > 0.0 && duration == edges[n - 2].start + edges[n - 2].duration && index == SIZE_MAX);
    expect("trajectory_sample_len",
           dqrrt_trajectory_sample_len(path, n, screw, &limits, edges, 256, 1.0, &count, NULL), DQRRT_STATUS_OK);
    check("a sample a second", count > (size_t)duration && count <= 4096);
    expect("trajectory_sample length",
           dqrrt_trajectory_sample(path, n, screw, &limits, edges, 256, 1.0, &orbit, NULL, 0, &written, NULL),
           DQRRT_STATUS_BUFFER_TOO_SMALL);
    check("the length query gives the count", written == count);
    expect("trajectory_sample without an orbit",
           dqrrt_trajectory_sample(path, n, screw, &limits, edges, 256, 1.0, NULL, rows, 4096, &written, NULL),
           DQRRT_STATUS_OK);
    check("no control without an orbit", written == count && rows[1].control[0] == 0.0);
    expect("trajectory_sample",
           dqrrt_trajectory_sample(path, n, screw, &limits, edges, 256, 1.0, &orbit, rows, 4096, &written, NULL),
           DQRRT_STATUS_OK);
    check("samples end at the goal node, at rest",
          rows[written - 1].t == duration &&
              memcmp(rows[written - 1].pose.position, path[n - 1].position, sizeof path[n - 1].position) == 0 &&
              rows[written - 1].velocity[0] == 0.0);
    expect("trajectory_state_at",
           dqrrt_trajectory_state_at(path, n, screw, &limits, edges, 256, rows[1].t, &orbit, &at, NULL),
           DQRRT_STATUS_OK);
    check("state_at is the sample", memcmp(&at, &rows[1], sizeof at) == 0);
    expect("trajectory_effort",
           dqrrt_trajectory_effort(path, n, screw, &limits, edges, 256, &orbit, efforts, 256, &effort, NULL),
           DQRRT_STATUS_OK);
    check("starting and stopping costs delta-v", effort.delta_v > 0.0 && effort.peak_control > 0.0);
    expect("trajectory_cw_reference",
           dqrrt_trajectory_cw_reference(path, n, screw, &limits, edges, 256, &orbit, impulses, 256, &reference,
                                         NULL),
           DQRRT_STATUS_OK);
    check("the CW reference is positive", reference > 0.0);
    expect("cw_transfer", dqrrt_cw_transfer(&orbit, &from, &to, 600.0, &transfer), DQRRT_STATUS_OK);
    from.velocity[0] = transfer.dv1[0];
    from.velocity[1] = transfer.dv1[1];
    from.velocity[2] = transfer.dv1[2];
    expect("cw_propagate", dqrrt_cw_propagate(&orbit, &from, 600.0, &later), DQRRT_STATUS_OK);
    check("the first impulse coasts to the target",
          fabs(later.position[0] - to.position[0]) < 1e-6 && fabs(later.position[1] - to.position[1]) < 1e-6 &&
              fabs(later.position[2] - to.position[2]) < 1e-6);
    /* misuses: each its status, nothing written */
    limits.a_max = -1.0;
    expect("bad a_max", dqrrt_rate_limits_validate(&limits), DQRRT_STATUS_ACCELERATION_LIMIT_INVALID);
    duration = -1.0;
    expect("time with a bad a_max", dqrrt_trajectory_time(path, n, screw, &limits, edges, 256, &duration, &index),
           DQRRT_STATUS_ACCELERATION_LIMIT_INVALID);
    check("nothing written", duration == -1.0 && index == SIZE_MAX);
    expect("default limits again", dqrrt_rate_limits_default(&limits), DQRRT_STATUS_OK);
    expect("one pose", dqrrt_trajectory_time(path, 1, screw, &limits, edges, 256, &duration, &index),
           DQRRT_STATUS_PATH_TOO_SHORT);
    expect("edges too short", dqrrt_trajectory_time(path, n, screw, &limits, edges, n - 2, &duration, &index),
           DQRRT_STATUS_BUFFER_TOO_SMALL);
    expect("bad steering", dqrrt_trajectory_time(path, n, 7u, &limits, edges, 256, &duration, &index),
           DQRRT_STATUS_INVALID_ARGUMENT);
    expect("dt 0", dqrrt_trajectory_sample_len(path, n, screw, &limits, edges, 256, 0.0, &count, NULL),
           DQRRT_STATUS_TIME_STEP_INVALID);
    expect("mean motion 0", dqrrt_orbit_init(0.0, &other), DQRRT_STATUS_MEAN_MOTION_INVALID);
    expect("altitude -1 m", dqrrt_orbit_at_altitude(-1.0, &other), DQRRT_STATUS_ALTITUDE_INVALID);
    expect("transfer over a whole orbit",
           dqrrt_cw_transfer(&orbit, &from, &to, 6.283185307179586 / orbit.mean_motion, &transfer),
           DQRRT_STATUS_TRANSFER_SINGULAR);
    from.position[0] = NAN;
    expect("non-finite state", dqrrt_cw_propagate(&orbit, &from, 1.0, &later), DQRRT_STATUS_STATE_INVALID);
    check("trajectory status names", strcmp(dqrrt_status_name(DQRRT_STATUS_TIMING_OVERFLOW), "TIMING_OVERFLOW") == 0 &&
                                         strcmp(dqrrt_status_name(25), "TRANSFER_SINGULAR") == 0);
}

/* The trajectory calls in single precision on a hand-made path (8 m along
 * y, then a quarter turn), into malloc'd (uninitialised) buffers. */
static void trajectory_float(void) {
    dqrrt_pose_f32 path[3] = {
        {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}},
        {{0.0f, 8.0f, 0.0f}, {1.0f, 0.0f, 0.0f, 0.0f}},
        {{0.0f, 8.0f, 0.0f}, {0.70710677f, 0.0f, 0.0f, 0.70710677f}},
    };
    dqrrt_edge_timing_f32 *edges = malloc(2 * sizeof *edges);
    dqrrt_sample_f32 *rows = malloc(512 * sizeof *rows);
    dqrrt_edge_effort_f32 *efforts = malloc(2 * sizeof *efforts);
    dqrrt_two_impulse_f32 *impulses = malloc(2 * sizeof *impulses);
    dqrrt_rate_limits_f32 limits;
    dqrrt_orbit_f32 orbit;
    dqrrt_sample_f32 at;
    dqrrt_effort_f32 effort;
    dqrrt_cw_state_f32 from = {{10.0f, -20.0f, 5.0f}, {0.0f, 0.0f, 0.0f}};
    dqrrt_cw_state_f32 to = {{-30.0f, 40.0f, 2.0f}, {0.0f, 0.0f, 0.0f}};
    dqrrt_cw_state_f32 later;
    dqrrt_two_impulse_f32 transfer;
    float duration = -1.0f;
    float reference = -1.0f;
    size_t count = 0;
    size_t written = 0;
    size_t index = SIZE_MAX;
    const uint32_t decoupled = DQRRT_STEERING_DECOUPLED;

    if (edges == NULL || rows == NULL || efforts == NULL || impulses == NULL) {
        check("malloc", 0);
        free(edges);
        free(rows);
        free(efforts);
        free(impulses);
        return;
    }
    expect("rate_limits_default_f32", dqrrt_rate_limits_default_f32(&limits), DQRRT_STATUS_OK);
    expect("rate_limits_validate_f32", dqrrt_rate_limits_validate_f32(&limits), DQRRT_STATUS_OK);
    expect("orbit_init_f32", dqrrt_orbit_init_f32(1.1314e-3f, &orbit), DQRRT_STATUS_OK);
    expect("orbit_at_altitude_f32", dqrrt_orbit_at_altitude_f32(400e3f, &orbit), DQRRT_STATUS_OK);
    expect("trajectory_time_f32", dqrrt_trajectory_time_f32(path, 3, decoupled, &limits, edges, 2, &duration, &index),
           DQRRT_STATUS_OK);
    /* 8 m at 0.1 m/s with 10 s ramps, then pi/2 at 0.02 rad/s with 10 s ramps */
    check("float duration", fabsf(duration - (90.0f + 1.5707964f / 0.02f + 10.0f)) < 0.05f);
    expect("trajectory_sample_len_f32",
           dqrrt_trajectory_sample_len_f32(path, 3, decoupled, &limits, edges, 2, 0.5f, &count, &index),
           DQRRT_STATUS_OK);
    check("float sample count", count > 2 * (size_t)duration && count <= 512);
    expect("trajectory_sample_f32",
           dqrrt_trajectory_sample_f32(path, 3, decoupled, &limits, edges, 2, 0.5f, &orbit, rows, 512, &written,
                                       &index),
           DQRRT_STATUS_OK);
    check("float samples", written == count && rows[written - 1].t == duration);
    expect("trajectory_state_at_f32",
           dqrrt_trajectory_state_at_f32(path, 3, decoupled, &limits, edges, 2, 150.0f, NULL, &at, &index),
           DQRRT_STATUS_OK);
    check("turning at 150 s, no control without an orbit", at.angular_velocity[2] > 0.0f && at.control[2] == 0.0f);
    expect("trajectory_effort_f32",
           dqrrt_trajectory_effort_f32(path, 3, decoupled, &limits, edges, 2, &orbit, efforts, 2, &effort, &index),
           DQRRT_STATUS_OK);
    check("float effort", effort.delta_v >= efforts[0].delta_v && efforts[0].delta_v > 0.2f);
    expect("trajectory_cw_reference_f32",
           dqrrt_trajectory_cw_reference_f32(path, 3, decoupled, &limits, edges, 2, &orbit, impulses, 2, &reference,
                                             &index),
           DQRRT_STATUS_OK);
    check("float CW reference", reference > 0.0f && reference < effort.delta_v);
    expect("cw_transfer_f32", dqrrt_cw_transfer_f32(&orbit, &from, &to, 600.0f, &transfer), DQRRT_STATUS_OK);
    expect("cw_propagate_f32", dqrrt_cw_propagate_f32(&orbit, &from, 600.0f, &later), DQRRT_STATUS_OK);
    check("float natural motion is finite", isfinite(later.position[0]) && isfinite(transfer.dv2[1]));
    /* a bad pose is named by its index */
    path[1].orientation[0] = 2.0f;
    expect("non-unit pose", dqrrt_trajectory_time_f32(path, 3, decoupled, &limits, edges, 2, &duration, &index),
           DQRRT_STATUS_POSE_INVALID);
    check("the bad pose's index", index == 1);
    free(edges);
    free(rows);
    free(efforts);
    free(impulses);
}

static void double_api(void) {
    dqrrt_config cfg;
    dqrrt_config_field field = DQRRT_CONFIG_FIELD_OTHER;
    dqrrt_planner *p = NULL;
    dqrrt_progress pr;
    size_t n = 0;
    size_t dense = 0;

    expect("config_default", dqrrt_config_default(&cfg), DQRRT_STATUS_OK);
    cfg.max_nodes = NODES;
    cfg.max_keep_out = SCENARIO_KEEP_OUT_COUNT;
    expect("config_check", dqrrt_config_check(&cfg, &field), DQRRT_STATUS_OK);
    check("valid config names no field", field == DQRRT_CONFIG_FIELD_NONE);
    check("size fits the block", dqrrt_planner_size(cfg.max_nodes, cfg.max_keep_out) <= sizeof block64);
    check("size 0 for no nodes", dqrrt_planner_size(0, 0) == 0);
    check("align is a power of two", (dqrrt_planner_align() & (dqrrt_planner_align() - 1)) == 0);

    /* calls before init */
    expect("run before init", dqrrt_planner_run((dqrrt_planner *)(void *)block64, 1, NULL),
           DQRRT_STATUS_NOT_INITIALIZED);
    expect("init NULL mem", dqrrt_planner_init(NULL, sizeof block64, &cfg, &p), DQRRT_STATUS_NULL_POINTER);
    expect("init short", dqrrt_planner_init(block64, 64, &cfg, &p), DQRRT_STATUS_BUFFER_TOO_SMALL);
    expect("init misaligned", dqrrt_planner_init((char *)block64 + 1, sizeof block64 - 8, &cfg, &p),
           DQRRT_STATUS_BAD_ALIGNMENT);
    cfg.goal_bias = 2.0;
    expect("init bad goal_bias", dqrrt_planner_init(block64, sizeof block64, &cfg, &p),
           DQRRT_STATUS_INVALID_CONFIG);
    expect("config_check bad goal_bias", dqrrt_config_check(&cfg, &field), DQRRT_STATUS_INVALID_CONFIG);
    check("field is GOAL_BIAS", field == DQRRT_CONFIG_FIELD_GOAL_BIAS);
    cfg.goal_bias = SCENARIO_GOAL_BIAS;

    expect("init", dqrrt_planner_init(block64, sizeof block64, &cfg, &p), DQRRT_STATUS_OK);
    check("handle is the block", (void *)p == (void *)block64);
    expect("run before start/goal", dqrrt_planner_run(p, 1, &pr), DQRRT_STATUS_WRONG_STATE);
    expect("add_keep_out", dqrrt_planner_add_keep_out(p, SCENARIO_KEEP_OUT, SCENARIO_KEEP_OUT_COUNT),
           DQRRT_STATUS_OK);
    expect("add_keep_out over capacity", dqrrt_planner_add_keep_out(p, SCENARIO_KEEP_OUT, 1),
           DQRRT_STATUS_CAPACITY_REACHED);
    expect("set_start_goal", dqrrt_planner_set_start_goal(p, &SCENARIO_START, &SCENARIO_GOAL, &SCENARIO_TOLERANCE),
           DQRRT_STATUS_OK);
    expect("last_error_field", dqrrt_planner_last_error_field(p, &field), DQRRT_STATUS_OK);
    check("no error field", field == DQRRT_CONFIG_FIELD_NONE);
    expect("path before solving", dqrrt_planner_path(p, path64, 256, &n), DQRRT_STATUS_NO_SOLUTION);
    /* bounded calls: a few hundred iterations per control cycle */
    do {
        expect("run", dqrrt_planner_run(p, CHUNK, &pr), DQRRT_STATUS_OK);
    } while (!pr.solved && pr.iterations < MAX_ITERATIONS);
    expect("progress", dqrrt_planner_progress(p, &pr), DQRRT_STATUS_OK);
    check("solved", pr.solved && isfinite(pr.best_cost));
    expect("path", dqrrt_planner_path(p, path64, 256, &n), DQRRT_STATUS_OK);
    check("path starts at the start", n >= 2 && memcmp(path64[0].position, SCENARIO_START.position,
                                                        sizeof SCENARIO_START.position) == 0);
    expect("dense_path length", dqrrt_planner_dense_path(p, 2.0, NULL, 0, &dense), DQRRT_STATUS_BUFFER_TOO_SMALL);
    check("dense path is longer", dense > n);
    expect("dense_path bad spacing", dqrrt_planner_dense_path(p, -1.0, NULL, 0, &dense),
           DQRRT_STATUS_INVALID_ARGUMENT);
    if (n >= 2) {
        trajectory_double(path64, n);
    }
    expect("reset", dqrrt_planner_reset(p), DQRRT_STATUS_OK);
    expect("path after reset", dqrrt_planner_path(p, path64, 256, &n), DQRRT_STATUS_NO_SOLUTION);
    /* the slot-reuse switches: off, on again, and NULL */
    expect("set_pruning off", dqrrt_planner_set_pruning(p, false), DQRRT_STATUS_OK);
    expect("set_reclaim off", dqrrt_planner_set_reclaim(p, false), DQRRT_STATUS_OK);
    expect("run without slot reuse", dqrrt_planner_run(p, CHUNK, &pr), DQRRT_STATUS_OK);
    expect("set_pruning on", dqrrt_planner_set_pruning(p, true), DQRRT_STATUS_OK);
    expect("set_reclaim on", dqrrt_planner_set_reclaim(p, true), DQRRT_STATUS_OK);
    expect("set_pruning NULL", dqrrt_planner_set_pruning(NULL, true), DQRRT_STATUS_NULL_POINTER);
    /* the anytime switches: off, a run, on again, and NULL */
    expect("set_informed_sampling off", dqrrt_planner_set_informed_sampling(p, false), DQRRT_STATUS_OK);
    expect("set_goal_edge off", dqrrt_planner_set_goal_edge(p, false), DQRRT_STATUS_OK);
    expect("set_ancestor_shortcut off", dqrrt_planner_set_ancestor_shortcut(p, false), DQRRT_STATUS_OK);
    expect("set_k_nearest off", dqrrt_planner_set_k_nearest(p, false), DQRRT_STATUS_OK);
    expect("run without anytime steps", dqrrt_planner_run(p, CHUNK, &pr), DQRRT_STATUS_OK);
    expect("set_informed_sampling on", dqrrt_planner_set_informed_sampling(p, true), DQRRT_STATUS_OK);
    expect("set_goal_edge on", dqrrt_planner_set_goal_edge(p, true), DQRRT_STATUS_OK);
    expect("set_ancestor_shortcut on", dqrrt_planner_set_ancestor_shortcut(p, true), DQRRT_STATUS_OK);
    expect("set_k_nearest on", dqrrt_planner_set_k_nearest(p, true), DQRRT_STATUS_OK);
    expect("set_k_nearest NULL", dqrrt_planner_set_k_nearest(NULL, true), DQRRT_STATUS_NULL_POINTER);
    expect("set_goal_edge NULL", dqrrt_planner_set_goal_edge(NULL, true), DQRRT_STATUS_NULL_POINTER);
    expect("set_cost motion", dqrrt_planner_set_cost(p, DQRRT_COST_MOTION), DQRRT_STATUS_OK);
    expect("run with the motion cost", dqrrt_planner_run(p, CHUNK, &pr), DQRRT_STATUS_OK);
    expect("set_cost unknown", dqrrt_planner_set_cost(p, 7u), DQRRT_STATUS_INVALID_ARGUMENT);
    expect("set_cost chord", dqrrt_planner_set_cost(p, DQRRT_COST_CHORD), DQRRT_STATUS_OK);
    /* a point block has no room for body spheres or ellipsoids */
    expect("add_body_spheres on a point block", dqrrt_planner_add_body_spheres(p, BODY, 1),
           DQRRT_STATUS_CAPACITY_REACHED);
    expect("deinit", dqrrt_planner_deinit(p), DQRRT_STATUS_OK);
    expect("progress after deinit", dqrrt_planner_progress(p, &pr), DQRRT_STATUS_NOT_INITIALIZED);
}

/* The same block as a body block: a chaser of BODY_COUNT spheres among the
 * scenario's zones and one keep-out ellipsoid. */
static void double_body_api(void) {
    dqrrt_config cfg;
    dqrrt_config_field field = DQRRT_CONFIG_FIELD_OTHER;
    dqrrt_planner *p = NULL;
    dqrrt_progress pr;
    dqrrt_ellipsoid bad = ELLIPSOID;
    dqrrt_sphere bad_body = BODY[0];
    size_t n = 0;

    expect("config_default", dqrrt_config_default(&cfg), DQRRT_STATUS_OK);
    cfg.max_nodes = NODES;
    cfg.max_keep_out = SCENARIO_KEEP_OUT_COUNT;
    check("size_for without shapes is size",
          dqrrt_planner_size_for(&cfg) == dqrrt_planner_size(cfg.max_nodes, cfg.max_keep_out));
    cfg.max_body_spheres = BODY_COUNT;
    cfg.max_ellipsoids = 1;
    check("size_for counts the shapes",
          dqrrt_planner_size_for(&cfg) > dqrrt_planner_size(NODES, SCENARIO_KEEP_OUT_COUNT));
    check("body block fits the block", dqrrt_planner_size_for(&cfg) <= sizeof block64);
    check("size_for NULL is 0", dqrrt_planner_size_for(NULL) == 0);
    expect("init body block", dqrrt_planner_init(block64, sizeof block64, &cfg, &p), DQRRT_STATUS_OK);
    expect("add_keep_out", dqrrt_planner_add_keep_out(p, SCENARIO_KEEP_OUT, SCENARIO_KEEP_OUT_COUNT),
           DQRRT_STATUS_OK);
    bad_body.radius = -1.0;
    expect("add_body_spheres bad radius", dqrrt_planner_add_body_spheres(p, &bad_body, 1),
           DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field", dqrrt_planner_last_error_field(p, &field), DQRRT_STATUS_OK);
    check("field is BODY", field == DQRRT_CONFIG_FIELD_BODY);
    expect("add_body_spheres", dqrrt_planner_add_body_spheres(p, BODY, BODY_COUNT), DQRRT_STATUS_OK);
    expect("add_body_spheres over capacity", dqrrt_planner_add_body_spheres(p, BODY, 1),
           DQRRT_STATUS_CAPACITY_REACHED);
    bad.orientation[0] = 0.0;
    bad.orientation[1] = 0.0;
    bad.orientation[2] = 0.0;
    bad.orientation[3] = 0.0;
    expect("add_keep_out_ellipsoids zero orientation", dqrrt_planner_add_keep_out_ellipsoids(p, &bad, 1),
           DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field", dqrrt_planner_last_error_field(p, &field), DQRRT_STATUS_OK);
    check("field is ELLIPSOID", field == DQRRT_CONFIG_FIELD_ELLIPSOID);
    expect("add_keep_out_ellipsoids", dqrrt_planner_add_keep_out_ellipsoids(p, &ELLIPSOID, 1), DQRRT_STATUS_OK);
    expect("set_start_goal", dqrrt_planner_set_start_goal(p, &SCENARIO_START, &SCENARIO_GOAL, &SCENARIO_TOLERANCE),
           DQRRT_STATUS_OK);
    do {
        expect("run", dqrrt_planner_run(p, CHUNK, &pr), DQRRT_STATUS_OK);
    } while (!pr.solved && pr.iterations < MAX_ITERATIONS);
    if (pr.solved) {
        expect("path", dqrrt_planner_path(p, path64, 256, &n), DQRRT_STATUS_OK);
        check("body path starts at the start", n >= 2 && memcmp(path64[0].position, SCENARIO_START.position,
                                                                 sizeof SCENARIO_START.position) == 0);
    } else {
        expect("path unsolved", dqrrt_planner_path(p, path64, 256, &n), DQRRT_STATUS_NO_SOLUTION);
    }
    expect("deinit", dqrrt_planner_deinit(p), DQRRT_STATUS_OK);
    expect("add_body_spheres after deinit", dqrrt_planner_add_body_spheres(p, BODY, 1),
           DQRRT_STATUS_NOT_INITIALIZED);
}

/* A float body block in malloc memory: BODY and ELLIPSOID in float. */
static void float_body_api(const dqrrt_sphere_f32 *zones, const dqrrt_pose_f32 *start, const dqrrt_pose_f32 *goal,
                           const dqrrt_goal_tolerance_f32 *tol) {
    dqrrt_config_f32 cfg;
    dqrrt_config_field field = DQRRT_CONFIG_FIELD_OTHER;
    dqrrt_planner_f32 *p = NULL;
    dqrrt_progress_f32 pr;
    dqrrt_sphere_f32 body[BODY_COUNT];
    dqrrt_ellipsoid_f32 e;
    size_t bytes;
    void *block32;
    unsigned i;

    for (i = 0; i < BODY_COUNT; i++) {
        body[i].center[0] = (float)BODY[i].center[0];
        body[i].center[1] = (float)BODY[i].center[1];
        body[i].center[2] = (float)BODY[i].center[2];
        body[i].radius = (float)BODY[i].radius;
    }
    for (i = 0; i < 3; i++) {
        e.center[i] = (float)ELLIPSOID.center[i];
        e.semi_axes[i] = (float)ELLIPSOID.semi_axes[i];
    }
    for (i = 0; i < 4; i++) {
        e.orientation[i] = (float)ELLIPSOID.orientation[i];
    }
    expect("config_default_f32", dqrrt_config_default_f32(&cfg), DQRRT_STATUS_OK);
    cfg.max_nodes = NODES;
    cfg.max_keep_out = SCENARIO_KEEP_OUT_COUNT;
    cfg.max_body_spheres = BODY_COUNT;
    cfg.max_ellipsoids = 1;
    bytes = dqrrt_planner_size_for_f32(&cfg);
    check("float body block is larger", bytes > dqrrt_planner_size_f32(NODES, SCENARIO_KEEP_OUT_COUNT));
    block32 = malloc(bytes);
    if (block32 == NULL) {
        check("malloc", 0);
        return;
    }
    expect("init_f32 body block", dqrrt_planner_init_f32(block32, bytes, &cfg, &p), DQRRT_STATUS_OK);
    expect("add_keep_out_f32", dqrrt_planner_add_keep_out_f32(p, zones, SCENARIO_KEEP_OUT_COUNT), DQRRT_STATUS_OK);
    expect("add_body_spheres_f32", dqrrt_planner_add_body_spheres_f32(p, body, BODY_COUNT), DQRRT_STATUS_OK);
    e.semi_axes[1] = 0.0f;
    expect("add_keep_out_ellipsoids_f32 zero semi-axis", dqrrt_planner_add_keep_out_ellipsoids_f32(p, &e, 1),
           DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field_f32", dqrrt_planner_last_error_field_f32(p, &field), DQRRT_STATUS_OK);
    check("float field is ELLIPSOID", field == DQRRT_CONFIG_FIELD_ELLIPSOID);
    e.semi_axes[1] = (float)ELLIPSOID.semi_axes[1];
    expect("add_keep_out_ellipsoids_f32", dqrrt_planner_add_keep_out_ellipsoids_f32(p, &e, 1), DQRRT_STATUS_OK);
    expect("add_keep_out_ellipsoids_f32 over capacity", dqrrt_planner_add_keep_out_ellipsoids_f32(p, &e, 1),
           DQRRT_STATUS_CAPACITY_REACHED);
    expect("set_start_goal_f32", dqrrt_planner_set_start_goal_f32(p, start, goal, tol), DQRRT_STATUS_OK);
    expect("set_pruning_f32 off", dqrrt_planner_set_pruning_f32(p, false), DQRRT_STATUS_OK);
    expect("set_reclaim_f32 off", dqrrt_planner_set_reclaim_f32(p, false), DQRRT_STATUS_OK);
    expect("run_f32 body", dqrrt_planner_run_f32(p, CHUNK, &pr), DQRRT_STATUS_OK);
    check("float body iterations counted", pr.iterations == CHUNK);
    expect("set_reclaim_f32 NULL", dqrrt_planner_set_reclaim_f32(NULL, true), DQRRT_STATUS_NULL_POINTER);
    expect("set_informed_sampling_f32 off", dqrrt_planner_set_informed_sampling_f32(p, false), DQRRT_STATUS_OK);
    expect("set_goal_edge_f32 off", dqrrt_planner_set_goal_edge_f32(p, false), DQRRT_STATUS_OK);
    expect("set_ancestor_shortcut_f32 off", dqrrt_planner_set_ancestor_shortcut_f32(p, false), DQRRT_STATUS_OK);
    expect("set_k_nearest_f32 off", dqrrt_planner_set_k_nearest_f32(p, false), DQRRT_STATUS_OK);
    expect("set_k_nearest_f32 NULL", dqrrt_planner_set_k_nearest_f32(NULL, true), DQRRT_STATUS_NULL_POINTER);
    expect("run_f32 body without anytime steps", dqrrt_planner_run_f32(p, CHUNK, &pr), DQRRT_STATUS_OK);
    expect("set_cost_f32 motion", dqrrt_planner_set_cost_f32(p, DQRRT_COST_MOTION), DQRRT_STATUS_OK);
    expect("run_f32 body with the motion cost", dqrrt_planner_run_f32(p, CHUNK, &pr), DQRRT_STATUS_OK);
    expect("set_cost_f32 NULL", dqrrt_planner_set_cost_f32(NULL, DQRRT_COST_CHORD), DQRRT_STATUS_NULL_POINTER);
    expect("set_ancestor_shortcut_f32 NULL", dqrrt_planner_set_ancestor_shortcut_f32(NULL, true),
           DQRRT_STATUS_NULL_POINTER);
    expect("deinit_f32", dqrrt_planner_deinit_f32(p), DQRRT_STATUS_OK);
    free(block32);
}

/* The constraint calls (issue 23) on a point block of the default scene:
 * a corridor far from the path, a loose keep-in cone on the cube's centre
 * and a keep-out cone the attitude (a turn about z) never nears; bad
 * inputs first, each naming its field. */
static const dqrrt_approach APPROACH = {{0.0, 0.0, 100.0}, {0.0, 0.0, 1.0}, 0.5, 1.0,
                                        {0.0, 0.0, 0.0}, {0.0, 0.0, -1.0}, 0.5};
static const dqrrt_keep_in KEEP_IN = {{1.0, 0.0, 0.0}, {50.0, 50.0, 50.0}, 3.0};
static const dqrrt_keep_out_cone KEEP_OUT_CONE = {{0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}, 0.5};

static void double_constraints_api(void) {
    dqrrt_config cfg;
    dqrrt_config_field field = DQRRT_CONFIG_FIELD_OTHER;
    dqrrt_planner *p = NULL;
    dqrrt_progress pr;
    dqrrt_approach bad = APPROACH;
    dqrrt_keep_in bad_in = KEEP_IN;
    dqrrt_keep_out_cone bad_out = KEEP_OUT_CONE;

    expect("config_default", dqrrt_config_default(&cfg), DQRRT_STATUS_OK);
    cfg.max_nodes = NODES;
    cfg.max_keep_out = SCENARIO_KEEP_OUT_COUNT;
    expect("init constrained", dqrrt_planner_init(block64, sizeof block64, &cfg, &p), DQRRT_STATUS_OK);
    expect("add_keep_out", dqrrt_planner_add_keep_out(p, SCENARIO_KEEP_OUT, SCENARIO_KEEP_OUT_COUNT),
           DQRRT_STATUS_OK);
    bad.axis[2] = 0.0;
    expect("set_approach zero axis", dqrrt_planner_set_approach(p, &bad), DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field", dqrrt_planner_last_error_field(p, &field), DQRRT_STATUS_OK);
    check("field is APPROACH_INVALID", field == DQRRT_CONFIG_FIELD_APPROACH_INVALID);
    bad = APPROACH;
    bad.alignment_half_angle = 4.0;
    expect("set_approach alignment angle", dqrrt_planner_set_approach(p, &bad), DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field", dqrrt_planner_last_error_field(p, &field), DQRRT_STATUS_OK);
    check("field is ALIGNMENT_INVALID", field == DQRRT_CONFIG_FIELD_ALIGNMENT_INVALID);
    expect("set_approach NULL", dqrrt_planner_set_approach(p, NULL), DQRRT_STATUS_NULL_POINTER);
    bad_in.half_angle = 0.0;
    expect("add_keep_in_cones zero angle", dqrrt_planner_add_keep_in_cones(p, &bad_in, 1),
           DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field", dqrrt_planner_last_error_field(p, &field), DQRRT_STATUS_OK);
    check("field is KEEP_IN_INVALID", field == DQRRT_CONFIG_FIELD_KEEP_IN_INVALID);
    bad_out.direction[2] = 0.0;
    expect("add_keep_out_cones zero direction", dqrrt_planner_add_keep_out_cones(p, &bad_out, 1),
           DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field", dqrrt_planner_last_error_field(p, &field), DQRRT_STATUS_OK);
    check("field is KEEP_OUT_CONE_INVALID", field == DQRRT_CONFIG_FIELD_KEEP_OUT_CONE_INVALID);
    expect("set_approach", dqrrt_planner_set_approach(p, &APPROACH), DQRRT_STATUS_OK);
    expect("add_keep_in_cones", dqrrt_planner_add_keep_in_cones(p, &KEEP_IN, 1), DQRRT_STATUS_OK);
    expect("set_start_goal", dqrrt_planner_set_start_goal(p, &SCENARIO_START, &SCENARIO_GOAL, &SCENARIO_TOLERANCE),
           DQRRT_STATUS_OK);
    /* READY: each call rebuilds */
    expect("add_keep_out_cones", dqrrt_planner_add_keep_out_cones(p, &KEEP_OUT_CONE, 1), DQRRT_STATUS_OK);
    expect("clear_approach", dqrrt_planner_clear_approach(p), DQRRT_STATUS_OK);
    expect("set_approach again", dqrrt_planner_set_approach(p, &APPROACH), DQRRT_STATUS_OK);
    expect("run constrained", dqrrt_planner_run(p, CHUNK, &pr), DQRRT_STATUS_OK);
    check("constrained iterations counted", pr.iterations == CHUNK);
    expect("deinit", dqrrt_planner_deinit(p), DQRRT_STATUS_OK);
    expect("set_approach after deinit", dqrrt_planner_set_approach(p, &APPROACH), DQRRT_STATUS_NOT_INITIALIZED);
}

/* The float twins, in malloc memory. */
static void float_constraints_api(const dqrrt_sphere_f32 *zones, const dqrrt_pose_f32 *start,
                                  const dqrrt_pose_f32 *goal, const dqrrt_goal_tolerance_f32 *tol) {
    dqrrt_config_f32 cfg;
    dqrrt_config_field field = DQRRT_CONFIG_FIELD_OTHER;
    dqrrt_planner_f32 *p = NULL;
    dqrrt_progress_f32 pr;
    dqrrt_approach_f32 a;
    dqrrt_keep_in_f32 k;
    dqrrt_keep_out_cone_f32 o;
    size_t bytes;
    void *block32;
    unsigned i;

    for (i = 0; i < 3; i++) {
        a.port[i] = (float)APPROACH.port[i];
        a.axis[i] = (float)APPROACH.axis[i];
        a.body_point[i] = (float)APPROACH.body_point[i];
        a.body_axis[i] = (float)APPROACH.body_axis[i];
        k.body_axis[i] = (float)KEEP_IN.body_axis[i];
        k.target[i] = (float)KEEP_IN.target[i];
        o.body_axis[i] = (float)KEEP_OUT_CONE.body_axis[i];
        o.direction[i] = (float)KEEP_OUT_CONE.direction[i];
    }
    a.half_angle = (float)APPROACH.half_angle;
    a.radius = (float)APPROACH.radius;
    a.alignment_half_angle = (float)APPROACH.alignment_half_angle;
    k.half_angle = (float)KEEP_IN.half_angle;
    o.half_angle = (float)KEEP_OUT_CONE.half_angle;
    expect("config_default_f32", dqrrt_config_default_f32(&cfg), DQRRT_STATUS_OK);
    cfg.max_nodes = NODES;
    cfg.max_keep_out = SCENARIO_KEEP_OUT_COUNT;
    bytes = dqrrt_planner_size_for_f32(&cfg);
    block32 = malloc(bytes);
    if (block32 == NULL) {
        check("malloc", 0);
        return;
    }
    expect("init_f32 constrained", dqrrt_planner_init_f32(block32, bytes, &cfg, &p), DQRRT_STATUS_OK);
    expect("add_keep_out_f32", dqrrt_planner_add_keep_out_f32(p, zones, SCENARIO_KEEP_OUT_COUNT), DQRRT_STATUS_OK);
    a.radius = -1.0f;
    expect("set_approach_f32 negative radius", dqrrt_planner_set_approach_f32(p, &a), DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field_f32", dqrrt_planner_last_error_field_f32(p, &field), DQRRT_STATUS_OK);
    check("float field is APPROACH_INVALID", field == DQRRT_CONFIG_FIELD_APPROACH_INVALID);
    a.radius = (float)APPROACH.radius;
    expect("set_approach_f32", dqrrt_planner_set_approach_f32(p, &a), DQRRT_STATUS_OK);
    expect("clear_approach_f32", dqrrt_planner_clear_approach_f32(p), DQRRT_STATUS_OK);
    expect("set_approach_f32 again", dqrrt_planner_set_approach_f32(p, &a), DQRRT_STATUS_OK);
    expect("add_keep_in_cones_f32", dqrrt_planner_add_keep_in_cones_f32(p, &k, 1), DQRRT_STATUS_OK);
    expect("set_start_goal_f32", dqrrt_planner_set_start_goal_f32(p, start, goal, tol), DQRRT_STATUS_OK);
    o.half_angle = 3.5f;
    expect("add_keep_out_cones_f32 angle", dqrrt_planner_add_keep_out_cones_f32(p, &o, 1),
           DQRRT_STATUS_INVALID_CONFIG);
    expect("last_error_field_f32", dqrrt_planner_last_error_field_f32(p, &field), DQRRT_STATUS_OK);
    check("float field is KEEP_OUT_CONE_INVALID", field == DQRRT_CONFIG_FIELD_KEEP_OUT_CONE_INVALID);
    o.half_angle = (float)KEEP_OUT_CONE.half_angle;
    expect("add_keep_out_cones_f32", dqrrt_planner_add_keep_out_cones_f32(p, &o, 1), DQRRT_STATUS_OK);
    expect("run_f32 constrained", dqrrt_planner_run_f32(p, CHUNK, &pr), DQRRT_STATUS_OK);
    check("float constrained iterations counted", pr.iterations == CHUNK);
    expect("deinit_f32", dqrrt_planner_deinit_f32(p), DQRRT_STATUS_OK);
    free(block32);
}

static void float_api(void) {
    dqrrt_config_f32 cfg;
    dqrrt_config_field field = DQRRT_CONFIG_FIELD_OTHER;
    dqrrt_planner_f32 *p = NULL;
    dqrrt_progress_f32 pr;
    dqrrt_sphere_f32 zones[SCENARIO_KEEP_OUT_COUNT];
    dqrrt_pose_f32 start;
    dqrrt_pose_f32 goal;
    dqrrt_goal_tolerance_f32 tol;
    size_t n = 0;
    size_t dense = 0;
    unsigned i;
    size_t bytes = dqrrt_planner_size_f32(NODES, SCENARIO_KEEP_OUT_COUNT);
    void *block32 = malloc(bytes);
    dqrrt_pose_f32 *path32 = malloc(256 * sizeof *path32);

    if (block32 == NULL || path32 == NULL) {
        check("malloc", 0);
        free(block32);
        free(path32);
        return;
    }

    for (i = 0; i < SCENARIO_KEEP_OUT_COUNT; i++) {
        zones[i].center[0] = (float)SCENARIO_KEEP_OUT[i].center[0];
        zones[i].center[1] = (float)SCENARIO_KEEP_OUT[i].center[1];
        zones[i].center[2] = (float)SCENARIO_KEEP_OUT[i].center[2];
        zones[i].radius = (float)SCENARIO_KEEP_OUT[i].radius;
    }
    to_f32_pose(&SCENARIO_START, &start);
    to_f32_pose(&SCENARIO_GOAL, &goal);
    tol.translation = (float)SCENARIO_TOLERANCE.translation;
    tol.rotation = (float)SCENARIO_TOLERANCE.rotation;

    expect("config_default_f32", dqrrt_config_default_f32(&cfg), DQRRT_STATUS_OK);
    cfg.max_nodes = NODES;
    cfg.max_keep_out = SCENARIO_KEEP_OUT_COUNT;
    expect("config_check_f32", dqrrt_config_check_f32(&cfg, &field), DQRRT_STATUS_OK);
    check("float size is positive", bytes > 0);
    check("float nodes are smaller", dqrrt_planner_size_f32(NODES, 0) < dqrrt_planner_size(NODES, 0));
    check("float align is a power of two", (dqrrt_planner_align_f32() & (dqrrt_planner_align_f32() - 1)) == 0);
    expect("init_f32", dqrrt_planner_init_f32(block32, bytes, &cfg, &p), DQRRT_STATUS_OK);
    /* a float handle is not a double planner */
    expect("double call on a float planner", dqrrt_planner_reset((dqrrt_planner *)(void *)p),
           DQRRT_STATUS_NOT_INITIALIZED);
    expect("add_keep_out_f32", dqrrt_planner_add_keep_out_f32(p, zones, SCENARIO_KEEP_OUT_COUNT), DQRRT_STATUS_OK);
    expect("set_start_goal_f32", dqrrt_planner_set_start_goal_f32(p, &start, &goal, &tol), DQRRT_STATUS_OK);
    expect("last_error_field_f32", dqrrt_planner_last_error_field_f32(p, &field), DQRRT_STATUS_OK);
    expect("run_f32", dqrrt_planner_run_f32(p, MAX_ITERATIONS, NULL), DQRRT_STATUS_OK);
    expect("progress_f32", dqrrt_planner_progress_f32(p, &pr), DQRRT_STATUS_OK);
    check("float iterations counted", pr.iterations == MAX_ITERATIONS);
    if (pr.solved) {
        expect("path_f32", dqrrt_planner_path_f32(p, path32, 256, &n), DQRRT_STATUS_OK);
        check("float path ends near the goal", n >= 2 && fabsf(path32[n - 1].position[0] - goal.position[0]) <= 1.0f);
        expect("dense_path_f32", dqrrt_planner_dense_path_f32(p, 2.0f, NULL, 0, &dense),
               DQRRT_STATUS_BUFFER_TOO_SMALL);
    } else {
        expect("path_f32 unsolved", dqrrt_planner_path_f32(p, path32, 256, &n), DQRRT_STATUS_NO_SOLUTION);
        expect("dense_path_f32 unsolved", dqrrt_planner_dense_path_f32(p, 2.0f, NULL, 0, &dense),
               DQRRT_STATUS_NO_SOLUTION);
    }
    expect("reset_f32", dqrrt_planner_reset_f32(p), DQRRT_STATUS_OK);
    expect("deinit_f32", dqrrt_planner_deinit_f32(p), DQRRT_STATUS_OK);
    free(path32);
    free(block32);
    float_body_api(zones, &start, &goal, &tol);
    float_constraints_api(zones, &start, &goal, &tol);
}

int main(void) {
    check("version matches the string", dqrrt_version() > 0 && strlen(dqrrt_version_string()) >= 5);
    check("status names", strcmp(dqrrt_status_name(DQRRT_STATUS_BUFFER_TOO_SMALL), "BUFFER_TOO_SMALL") == 0 &&
                              strcmp(dqrrt_status_name(-7), "UNKNOWN") == 0);
    check("field names", strcmp(dqrrt_config_field_name(DQRRT_CONFIG_FIELD_W_R), "W_R") == 0 &&
                             strcmp(dqrrt_config_field_name(1000), "UNKNOWN") == 0);
    check("body field names",
          strcmp(dqrrt_config_field_name(DQRRT_CONFIG_FIELD_BODY), "BODY") == 0 &&
              strcmp(dqrrt_config_field_name(DQRRT_CONFIG_FIELD_MAX_ELLIPSOIDS), "MAX_ELLIPSOIDS") == 0);
    double_api();
    double_body_api();
    double_constraints_api();
    float_api();
    trajectory_float();
    if (failures != 0) {
        fprintf(stderr, "every_export: %d checks failed\n", failures);
        return 1;
    }
    printf("every_export: dqrrt %s, all checks passed (double and float)\n", dqrrt_version_string());
    return 0;
}
