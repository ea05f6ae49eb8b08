/*
 * Plans the default scenario (multi-obstacle-3d, embedded in
 * default_scenario.h) through the dqrrt C API, then flies its path: times
 * it under rate limits, samples it, and costs it in the Hill frame of a
 * circular orbit (400 km unless --altitude-km says otherwise).
 *
 *   trajectory [--seed N] [--steering screw|decoupled] [--dt S] [--altitude-km H] [--csv | --bits]
 *
 * Default output: duration, peak control acceleration, delta-v and the
 * two-impulse CW reference. --csv prints the samples as the `plan`
 * example's trajectory CSV (t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,ux,uy,uz).
 * --bits prints the hexadecimal bit patterns of every number the
 * trajectory calls write (edge timings, samples, state at mid-time,
 * effort, CW reference), for an exact comparison with the Rust API
 * (`cargo run -p dqrrt-ffi --example rust_trajectory`, see .ci/capi.sh).
 * Exit status: 0 on success, 1 when the plan is unsolved, 2 on an API
 * error or a bad argument.
 *
 * No heap: the planner, the path, the edge timings and the samples live in
 * static buffers; the sample count is asked for first.
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dqrrt.h"
#include "default_scenario.h"

#define BLOCK_BYTES (400u * 1024u)
#define PATH_CAPACITY 512u
#define SAMPLE_CAPACITY 20000u

static uint64_t block[BLOCK_BYTES / sizeof(uint64_t)];
static dqrrt_pose path[PATH_CAPACITY];
static dqrrt_edge_timing edges[PATH_CAPACITY];
static dqrrt_edge_effort efforts[PATH_CAPACITY];
static dqrrt_two_impulse impulses[PATH_CAPACITY];
static dqrrt_sample samples[SAMPLE_CAPACITY];

/* Prints the failing call and its status (and the pose or edge it names);
 * returns the exit code 2. */
static int fail(const char *call, dqrrt_status s, size_t index) {
    fprintf(stderr, "trajectory: %s failed: %s (%d)", call, dqrrt_status_name(s), (int)s);
    if (index != SIZE_MAX) {
        fprintf(stderr, " at %lu", (unsigned long)index);
    }
    fprintf(stderr, "\n");
    return 2;
}

static int parse_double(const char *text, double *out) {
    char *end = NULL;
    if (text == NULL || *text == '\0') {
        return 0;
    }
    *out = strtod(text, &end);
    return *end == '\0';
}

static void bits(const double *v, size_t n) {
    size_t i;
    for (i = 0; i < n; i++) {
        uint64_t b;
        memcpy(&b, &v[i], sizeof b);
        printf("%s%016" PRIx64, i == 0 ? "" : " ", b);
    }
    printf("\n");
}

static void sample_bits(const dqrrt_sample *s) {
    double v[17];
    v[0] = s->t;
    memcpy(v + 1, s->pose.position, sizeof s->pose.position);
    memcpy(v + 4, s->pose.orientation, sizeof s->pose.orientation);
    memcpy(v + 8, s->velocity, sizeof s->velocity);
    memcpy(v + 11, s->angular_velocity, sizeof s->angular_velocity);
    memcpy(v + 14, s->control, sizeof s->control);
    bits(v, 17);
}

int main(int argc, char **argv) {
    uint64_t seed = SCENARIO_SEED;
    uint32_t steering = DQRRT_STEERING_SCREW;
    double dt = 1.0;
    double altitude_km = 400.0;
    int csv = 0;
    int print_bits = 0;
    int i;
    size_t k;
    dqrrt_config cfg;
    dqrrt_planner *planner = NULL;
    dqrrt_progress progress;
    dqrrt_rate_limits limits;
    dqrrt_orbit orbit;
    dqrrt_effort effort;
    dqrrt_sample mid;
    dqrrt_status s;
    double duration = 0.0;
    double reference = 0.0;
    size_t n = 0;
    size_t count = 0;
    size_t index = SIZE_MAX;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc) {
            char *end = NULL;
            seed = (uint64_t)strtoull(argv[++i], &end, 10);
            if (*end != '\0') {
                fprintf(stderr, "trajectory: bad --seed\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--steering") == 0 && i + 1 < argc) {
            i++;
            if (strcmp(argv[i], "screw") == 0) {
                steering = DQRRT_STEERING_SCREW;
            } else if (strcmp(argv[i], "decoupled") == 0) {
                steering = DQRRT_STEERING_DECOUPLED;
            } else {
                fprintf(stderr, "trajectory: bad --steering (screw|decoupled)\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--dt") == 0 && i + 1 < argc) {
            if (!parse_double(argv[++i], &dt)) {
                fprintf(stderr, "trajectory: bad --dt\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--altitude-km") == 0 && i + 1 < argc) {
            if (!parse_double(argv[++i], &altitude_km)) {
                fprintf(stderr, "trajectory: bad --altitude-km\n");
                return 2;
            }
        } else if (strcmp(argv[i], "--csv") == 0) {
            csv = 1;
        } else if (strcmp(argv[i], "--bits") == 0) {
            print_bits = 1;
        } else {
            fprintf(stderr, "usage: trajectory [--seed N] [--steering screw|decoupled] [--dt S] "
                            "[--altitude-km H] [--csv | --bits]\n");
            return 2;
        }
    }

    /* Plan: the scenario's settings on top of the library defaults. */
    s = dqrrt_config_default(&cfg);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_config_default", s, SIZE_MAX);
    }
    cfg.bounds = SCENARIO_BOUNDS;
    cfg.max_step = SCENARIO_MAX_STEP;
    cfg.goal_bias = SCENARIO_GOAL_BIAS;
    cfg.w_t = SCENARIO_W_T;
    cfg.w_r = SCENARIO_W_R;
    cfg.edge_resolution = SCENARIO_EDGE_RESOLUTION;
    cfg.rewire = DQRRT_REWIRE_FIXED;
    cfg.rewire_radius = SCENARIO_REWIRE_RADIUS;
    cfg.max_neighbours = DQRRT_MAX_NEIGHBOURS;
    cfg.max_nodes = SCENARIO_MAX_NODES;
    cfg.max_keep_out = SCENARIO_KEEP_OUT_COUNT;
    cfg.steering = steering;
    cfg.seed = seed;
    if (dqrrt_planner_size(cfg.max_nodes, cfg.max_keep_out) > sizeof block) {
        fprintf(stderr, "trajectory: the block is too small\n");
        return 2;
    }
    s = dqrrt_planner_init(block, sizeof block, &cfg, &planner);
    if (s == DQRRT_STATUS_OK) {
        s = dqrrt_planner_add_keep_out(planner, SCENARIO_KEEP_OUT, SCENARIO_KEEP_OUT_COUNT);
    }
    if (s == DQRRT_STATUS_OK) {
        s = dqrrt_planner_set_start_goal(planner, &SCENARIO_START, &SCENARIO_GOAL, &SCENARIO_TOLERANCE);
    }
    if (s == DQRRT_STATUS_OK) {
        s = dqrrt_planner_run(planner, SCENARIO_MAX_ITERATIONS, &progress);
    }
    if (s != DQRRT_STATUS_OK) {
        return fail("planning", s, SIZE_MAX);
    }
    s = dqrrt_planner_path(planner, path, PATH_CAPACITY, &n);
    if (s == DQRRT_STATUS_NO_SOLUTION) {
        fprintf(stderr, "trajectory: no path after %u iterations\n", (unsigned)progress.iterations);
        return 1;
    }
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_planner_path", s, SIZE_MAX);
    }

    /* Fly it: the default limits, the orbit's Hill frame. */
    s = dqrrt_rate_limits_default(&limits);
    if (s == DQRRT_STATUS_OK) {
        s = dqrrt_rate_limits_validate(&limits);
    }
    if (s == DQRRT_STATUS_OK) {
        s = dqrrt_orbit_at_altitude(altitude_km * 1e3, &orbit);
    }
    if (s != DQRRT_STATUS_OK) {
        return fail("limits and orbit", s, SIZE_MAX);
    }
    s = dqrrt_trajectory_time(path, n, steering, &limits, edges, PATH_CAPACITY, &duration, &index);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_trajectory_time", s, index);
    }
    /* Ask for the sample count (buf NULL, len 0), then sample. */
    s = dqrrt_trajectory_sample(path, n, steering, &limits, edges, PATH_CAPACITY, dt, &orbit, NULL, 0, &count,
                                &index);
    if (s != DQRRT_STATUS_BUFFER_TOO_SMALL) {
        return fail("dqrrt_trajectory_sample (length)", s, index);
    }
    if (count > SAMPLE_CAPACITY) {
        fprintf(stderr, "trajectory: %lu samples do not fit %u: raise --dt\n", (unsigned long)count,
                SAMPLE_CAPACITY);
        return 2;
    }
    s = dqrrt_trajectory_sample(path, n, steering, &limits, edges, PATH_CAPACITY, dt, &orbit, samples,
                                SAMPLE_CAPACITY, &count, &index);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_trajectory_sample", s, index);
    }
    s = dqrrt_trajectory_state_at(path, n, steering, &limits, edges, PATH_CAPACITY, duration / 2.0, &orbit, &mid,
                                  &index);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_trajectory_state_at", s, index);
    }
    s = dqrrt_trajectory_effort(path, n, steering, &limits, edges, PATH_CAPACITY, &orbit, efforts, PATH_CAPACITY,
                                &effort, &index);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_trajectory_effort", s, index);
    }
    s = dqrrt_trajectory_cw_reference(path, n, steering, &limits, edges, PATH_CAPACITY, &orbit, impulses,
                                      PATH_CAPACITY, &reference, &index);
    if (s != DQRRT_STATUS_OK) {
        return fail("dqrrt_trajectory_cw_reference", s, index);
    }

    if (print_bits) {
        for (k = 0; k + 1 < n; k++) {
            const dqrrt_edge_timing *e = &edges[k];
            double v[11];
            v[0] = e->start;
            v[1] = e->duration;
            v[2] = e->ramp;
            v[3] = e->cruise;
            v[4] = e->peak_rate;
            v[5] = e->accel;
            v[6] = e->length;
            v[7] = e->angle;
            v[8] = e->curvature;
            v[9] = e->orientation_sign;
            v[10] = e->peak_speed;
            bits(v, 11);
        }
        for (k = 0; k < count; k++) {
            sample_bits(&samples[k]);
        }
        sample_bits(&mid);
        for (k = 0; k + 1 < n; k++) {
            double v[8];
            v[0] = efforts[k].delta_v;
            v[1] = efforts[k].peak_control;
            memcpy(v + 2, impulses[k].dv1, sizeof impulses[k].dv1);
            memcpy(v + 5, impulses[k].dv2, sizeof impulses[k].dv2);
            bits(v, 8);
        }
        {
            double v[4];
            v[0] = duration;
            v[1] = effort.delta_v;
            v[2] = effort.peak_control;
            v[3] = reference;
            bits(v, 4);
        }
        return 0;
    }
    if (csv) {
        printf("t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,ux,uy,uz\n");
        for (k = 0; k < count; k++) {
            const dqrrt_sample *r = &samples[k];
            printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                   "%.17g,%.17g\n",
                   r->t, r->pose.position[0], r->pose.position[1], r->pose.position[2], r->pose.orientation[0],
                   r->pose.orientation[1], r->pose.orientation[2], r->pose.orientation[3], r->velocity[0],
                   r->velocity[1], r->velocity[2], r->angular_velocity[0], r->angular_velocity[1],
                   r->angular_velocity[2], r->control[0], r->control[1], r->control[2]);
        }
        return 0;
    }
    printf("dqrrt %s (C API, double), scenario %s, seed %" PRIu64 ", %s steering\n", dqrrt_version_string(),
           SCENARIO_NAME, seed, steering == DQRRT_STEERING_SCREW ? "screw" : "decoupled");
    printf("path          %lu poses\n", (unsigned long)n);
    printf("limits        v_max %g m/s, w_max %g rad/s, a_max %g m/s^2, alpha_max %g rad/s^2\n", limits.v_max,
           limits.w_max, limits.a_max, limits.alpha_max);
    printf("orbit         %g km, n = %.6e rad/s\n", altitude_km, orbit.mean_motion);
    printf("duration      %.3f s\n", duration);
    printf("samples       %lu at dt = %g s\n", (unsigned long)count, dt);
    printf("peak control  %.6e m/s^2\n", effort.peak_control);
    printf("delta-v       %.6f m/s\n", effort.delta_v);
    printf("CW reference  %.6f m/s (two impulses per edge, natural-motion arcs)\n", reference);
    return 0;
}
