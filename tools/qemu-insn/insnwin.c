/*
 * insnwin: a QEMU TCG plugin that counts executed guest instructions exactly
 * inside windows delimited by two code addresses.
 *
 *   qemu-system-arm ... -plugin ./libinsnwin.so,start=0xADDR,stop=0xADDR[,prof=1[,win=K]][,count=0xADDR]... -d plugin
 *
 * A window opens when the instruction at `start` is about to execute and
 * closes when the one at `stop` is (so it covers [start, stop) in execution
 * order; an empty window, start immediately followed by a call of stop,
 * reads the instructions of the start function plus the call). Each closed
 * window prints one line:
 *
 *   insnwin: window K insns N
 *
 * and the run ends with `insnwin: total N insns` (everything executed).
 * With prof=1 it also prints, at exit, `insnprof: 0xADDR N` for every
 * translation block executed inside windows (N = executions x block length,
 * an estimate at window edges and where a block is left early); a script
 * maps the addresses to functions. With win=K as well, only window K (0 is
 * the first) is profiled. Each count=0xADDR (up to 8) counts how many times
 * the instruction at ADDR (e.g. a function's entry) executes inside each
 * window, printed when the window closes:
 *
 *   insncount: window K 0xADDR N
 *
 * Every instruction gets an inline add to one 64-bit counter (no helper
 * call), so the count is exact and deterministic, with no -icount. These are
 * instructions, not cycles: QEMU has no cycle model.
 *
 * Written against the plugin API of QEMU 7.2 (version 1, Debian 12's
 * qemu-system-*). The few declarations it needs are copied here from that
 * version's qemu-plugin.h, so no QEMU headers are required; QEMU refuses to
 * load the plugin if the API does not match. Single vCPU only.
 *
 * Build: gcc -shared -fPIC -O2 -Wall -Wextra -o libinsnwin.so insnwin.c
 */
#include <inttypes.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- from QEMU 7.2 include/qemu/qemu-plugin.h (API version 1) ---- */
typedef uint64_t qemu_plugin_id_t;
struct qemu_plugin_tb;
struct qemu_plugin_insn;
typedef struct {
    const char *target_name;
    struct {
        int min;
        int cur;
    } version;
    bool system_emulation;
    union {
        struct {
            int smp_vcpus;
            int max_vcpus;
        } system;
    };
} qemu_info_t;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t, struct qemu_plugin_tb *);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void *userdata);
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t, void *userdata);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t, qemu_plugin_vcpu_tb_trans_cb_t);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb *);
uint64_t qemu_plugin_tb_vaddr(const struct qemu_plugin_tb *);
struct qemu_plugin_insn *qemu_plugin_tb_get_insn(const struct qemu_plugin_tb *, size_t);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn *);
void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn *, enum qemu_plugin_op, void *, uint64_t);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn *, qemu_plugin_vcpu_udata_cb_t,
                                            enum qemu_plugin_cb_flags, void *);
void qemu_plugin_register_vcpu_tb_exec_cb(struct qemu_plugin_tb *, qemu_plugin_vcpu_udata_cb_t,
                                          enum qemu_plugin_cb_flags, void *);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t, qemu_plugin_udata_cb_t, void *);
void qemu_plugin_outs(const char *);
/* ---- end of the copied declarations ---- */

__attribute__((visibility("default"))) int qemu_plugin_version = 1;

static uint64_t count;          /* every executed instruction */
static uint64_t at_start;       /* count when the open window opened */
static bool in_window;
static unsigned windows;
static uint64_t start_addr = ~0ull, stop_addr = ~0ull;
static bool prof;
static long prof_window = -1;   /* win=K: profile only window K; -1: all */
#define MAX_COUNTS 8
static uint64_t count_addr[MAX_COUNTS];  /* count=0xADDR: executions per window */
static uint64_t count_hits[MAX_COUNTS];
static size_t n_counts;

/* prof=1: per-block execution counts inside windows (open addressing). */
struct block {
    uint64_t vaddr;
    uint64_t n_insns;
    uint64_t execs;
};
#define TABLE_BITS 16
#define TABLE_SIZE (1u << TABLE_BITS)
static struct block *table;
static size_t used;

static struct block *block_for(uint64_t vaddr, uint64_t n)
{
    size_t i = (size_t)((vaddr * 0x9E3779B97F4A7C15ull) >> (64 - TABLE_BITS));
    for (;;) {
        struct block *b = &table[i];
        if (b->n_insns == 0) {
            if (used + 1 >= TABLE_SIZE) {
                return NULL;
            }
            used++;
            b->vaddr = vaddr;
            b->n_insns = n;
            return b;
        }
        if (b->vaddr == vaddr && b->n_insns == n) {
            return b;
        }
        i = (i + 1) & (TABLE_SIZE - 1);
    }
}

/* Exec callbacks run before the instruction's own inline add. */
static void on_start(unsigned int vcpu, void *u)
{
    (void)vcpu;
    (void)u;
    at_start = count;
    in_window = true;
}

static void on_stop(unsigned int vcpu, void *u)
{
    (void)vcpu;
    (void)u;
    if (!in_window) {
        return;
    }
    in_window = false;
    char buf[96];
    for (size_t i = 0; i < n_counts; i++) {
        snprintf(buf, sizeof buf, "insncount: window %u 0x%" PRIx64 " %" PRIu64 "\n", windows, count_addr[i],
                 count_hits[i]);
        qemu_plugin_outs(buf);
        count_hits[i] = 0;
    }
    snprintf(buf, sizeof buf, "insnwin: window %u insns %" PRIu64 "\n", windows++, count - at_start);
    qemu_plugin_outs(buf);
}

static void on_counted(unsigned int vcpu, void *u)
{
    (void)vcpu;
    if (in_window) {
        count_hits[(size_t)u]++;
    }
}

static void on_block(unsigned int vcpu, void *u)
{
    (void)vcpu;
    if (in_window && (prof_window < 0 || (long)windows == prof_window)) {
        ((struct block *)u)->execs++;
    }
}

static void on_tb(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    size_t n = qemu_plugin_tb_n_insns(tb);
    for (size_t i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t pc = qemu_plugin_insn_vaddr(insn);
        if (pc == start_addr) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_start, QEMU_PLUGIN_CB_NO_REGS, NULL);
        }
        if (pc == stop_addr) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_stop, QEMU_PLUGIN_CB_NO_REGS, NULL);
        }
        for (size_t k = 0; k < n_counts; k++) {
            if (pc == count_addr[k]) {
                qemu_plugin_register_vcpu_insn_exec_cb(insn, on_counted, QEMU_PLUGIN_CB_NO_REGS, (void *)k);
            }
        }
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &count, 1);
    }
    if (prof) {
        struct block *b = block_for(qemu_plugin_tb_vaddr(tb), n);
        if (b) {
            qemu_plugin_register_vcpu_tb_exec_cb(tb, on_block, QEMU_PLUGIN_CB_NO_REGS, b);
        }
    }
}

static void on_atexit(qemu_plugin_id_t id, void *u)
{
    (void)id;
    (void)u;
    char buf[96];
    if (prof) {
        for (size_t i = 0; i < TABLE_SIZE; i++) {
            if (table[i].execs) {
                snprintf(buf, sizeof buf, "insnprof: 0x%" PRIx64 " %" PRIu64 "\n", table[i].vaddr,
                         table[i].execs * table[i].n_insns);
                qemu_plugin_outs(buf);
            }
        }
    }
    snprintf(buf, sizeof buf, "insnwin: total %" PRIu64 " insns\n", count);
    qemu_plugin_outs(buf);
}

__attribute__((visibility("default"))) int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info,
                                                               int argc, char **argv)
{
    if (info->system_emulation && info->system.smp_vcpus != 1) {
        fprintf(stderr, "insnwin: one vCPU only\n");
        return -1;
    }
    for (int i = 0; i < argc; i++) {
        if (!strncmp(argv[i], "start=", 6)) {
            start_addr = strtoull(argv[i] + 6, NULL, 0);
        } else if (!strncmp(argv[i], "stop=", 5)) {
            stop_addr = strtoull(argv[i] + 5, NULL, 0);
        } else if (!strcmp(argv[i], "prof=1")) {
            prof = true;
        } else if (!strncmp(argv[i], "win=", 4)) {
            prof_window = strtol(argv[i] + 4, NULL, 0);
        } else if (!strncmp(argv[i], "count=", 6) && n_counts < MAX_COUNTS) {
            count_addr[n_counts++] = strtoull(argv[i] + 6, NULL, 0);
        } else {
            fprintf(stderr, "insnwin: unknown argument '%s'\n", argv[i]);
            return -1;
        }
    }
    if (prof) {
        table = calloc(TABLE_SIZE, sizeof *table);
        if (!table) {
            return -1;
        }
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb);
    qemu_plugin_register_atexit_cb(id, on_atexit, NULL);
    return 0;
}
