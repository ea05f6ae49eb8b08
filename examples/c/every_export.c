/*
 * Calls every function of the dqrrt C API, in both precisions, and checks
 * the statuses of a short plan, of a plan with a chaser body and a keep-out
 * ellipsoid, and of a few misuses. Its main job is the link-time no-panic
 * proof (.ci/capi.sh): linked with --gc-sections against a library built
 * with the `no-panic-proof` feature, it only links if no exported function
 * can reach the panic handler. Exit status 0 when every check holds.
 *
 * The float planner and its path buffer come from malloc (uninitialised),
 * so that valgrind reports any read of memory the library did not write.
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
    expect("reset", dqrrt_planner_reset(p), DQRRT_STATUS_OK);
    expect("path after reset", dqrrt_planner_path(p, path64, 256, &n), DQRRT_STATUS_NO_SOLUTION);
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
    expect("run_f32 body", dqrrt_planner_run_f32(p, CHUNK, &pr), DQRRT_STATUS_OK);
    check("float body iterations counted", pr.iterations == CHUNK);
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
    float_api();
    if (failures != 0) {
        fprintf(stderr, "every_export: %d checks failed\n", failures);
        return 1;
    }
    printf("every_export: dqrrt %s, all checks passed (double and float)\n", dqrrt_version_string());
    return 0;
}
