/*
 * A qemu-user TCG plugin that counts the guest's executed instructions exactly and records the
 * running count at every system call of one number (default 113, aarch64's clock_gettime:
 * qemu-user 7.2 gives an aarch64 guest no vDSO, so every clock read is a system call). The
 * latency program reads the clock before and after each tick (and between the stages with
 * --stages), so the differences between consecutive marks are the instructions of each tick
 * (or stage), the clock read's own few dozen instructions included.
 *
 *   qemu-aarch64 -cpu cortex-a72 -plugin ./libtickcount.so,out=marks.txt[,syscall=113] PROGRAM
 *
 * marks.txt: one running count per line at each marked system call, then "total N".
 * Built by scripts/qemu-insn-plugin (next to qemu's own libinsn.so) against the installed
 * qemu's qemu-plugin.h; used by scripts/arm-instructions.
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <qemu-plugin.h>

QEMU_PLUGIN_EXPORT int qemu_plugin_version = QEMU_PLUGIN_VERSION;

static uint64_t executed;
static int64_t marked_syscall = 113;
static uint64_t *marks;
static size_t n_marks;
static size_t capacity;
static char *out_path;

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    size_t n = qemu_plugin_tb_n_insns(tb);
    for (size_t i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &executed, 1);
    }
}

static void on_syscall(qemu_plugin_id_t id, unsigned int vcpu, int64_t num, uint64_t a1,
                       uint64_t a2, uint64_t a3, uint64_t a4, uint64_t a5, uint64_t a6,
                       uint64_t a7, uint64_t a8)
{
    (void)id, (void)vcpu, (void)a1, (void)a2, (void)a3, (void)a4, (void)a5, (void)a6, (void)a7,
        (void)a8;
    if (num != marked_syscall) {
        return;
    }
    if (n_marks == capacity) {
        size_t grown = capacity ? 2 * capacity : 1 << 16;
        uint64_t *m = realloc(marks, grown * sizeof *marks);
        if (!m) {
            return; /* out of memory: the marks stop; the script sees too few and says so */
        }
        marks = m;
        capacity = grown;
    }
    marks[n_marks++] = executed;
}

static void write_marks(qemu_plugin_id_t id, void *p)
{
    (void)id, (void)p;
    FILE *f = fopen(out_path, "w");
    if (!f) {
        fprintf(stderr, "qemu-tick-counter: cannot write %s\n", out_path);
        return;
    }
    for (size_t i = 0; i < n_marks; i++) {
        fprintf(f, "%" PRIu64 "\n", marks[i]);
    }
    fprintf(f, "total %" PRIu64 "\n", executed);
    fclose(f);
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc,
                                           char **argv)
{
    (void)info;
    for (int i = 0; i < argc; i++) {
        if (strncmp(argv[i], "out=", 4) == 0) {
            out_path = strdup(argv[i] + 4);
        } else if (strncmp(argv[i], "syscall=", 8) == 0) {
            marked_syscall = strtoll(argv[i] + 8, NULL, 10);
        } else {
            fprintf(stderr, "qemu-tick-counter: unknown option %s\n", argv[i]);
            return -1;
        }
    }
    if (!out_path) {
        fprintf(stderr, "qemu-tick-counter: needs out=PATH\n");
        return -1;
    }
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_vcpu_syscall_cb(id, on_syscall);
    qemu_plugin_register_atexit_cb(id, write_marks, NULL);
    return 0;
}
