/*
 * A qemu-user TCG plugin that counts the guest's executed instructions per function symbol
 * (qemu's best-effort lookup in the guest binary's symbol table: code inlined into a function
 * counts as that function's; a shared library's code, glibc's memcpy say, is not named and
 * counts under "?"). With the counts of a run of 1 tick and of 1 + N ticks, the difference
 * divided by N is each function's share of a tick.
 *
 *   qemu-aarch64 -cpu cortex-a72 -plugin ./libsymprofile.so,out=profile.txt PROGRAM
 *
 * profile.txt: "COUNT SYMBOL" per symbol, unsorted.
 *
 * With callers=SYM1:SYM2:..., the instructions of those functions (glibc's memcpy, sincos, ...)
 * are also counted as "SYM<-CALLER" under the function whose block ran last before them: the
 * caller, as far as control flow tells (slower: a callback at every block).
 *
 * Built by scripts/qemu-insn-plugin.
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glib.h>
#include <qemu-plugin.h>

QEMU_PLUGIN_EXPORT int qemu_plugin_version = QEMU_PLUGIN_VERSION;

/* One translated block: its symbol, its instruction count and how often it ran. */
struct block {
    const char *symbol;
    uint64_t n_insns;
    uint64_t executions;
    int traced; /* one of the `callers=` functions */
    struct block *next;
};

static struct block *blocks;
static char **traced_names;
static int n_traced;
/* Instructions of traced functions per "SYM<-CALLER" (keys owned by the table). */
static GHashTable *by_caller;
static const char *last_other = "?";

static void on_block(unsigned int vcpu, void *data)
{
    (void)vcpu;
    struct block *b = data;
    if (!b->traced) {
        if (strcmp(b->symbol, "?") != 0) { /* linker stubs have no symbol: see through them */
            last_other = b->symbol;
        }
        return;
    }
    char *key = g_strdup_printf("%s<-%s", b->symbol, last_other);
    uint64_t *t = g_hash_table_lookup(by_caller, key);
    if (!t) {
        t = g_new0(uint64_t, 1);
        g_hash_table_insert(by_caller, key, t);
    } else {
        g_free(key);
    }
    *t += b->n_insns;
}
static GMutex lock;
static char *out_path;

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    size_t n = qemu_plugin_tb_n_insns(tb);
    if (n == 0) {
        return;
    }
    struct block *b = calloc(1, sizeof *b);
    if (!b) {
        return; /* out of memory: this block goes uncounted */
    }
    const char *s = qemu_plugin_insn_symbol(qemu_plugin_tb_get_insn(tb, 0));
    b->symbol = s ? s : "?";
    b->n_insns = n;
    for (int i = 0; i < n_traced; i++) {
        b->traced |= strcmp(b->symbol, traced_names[i]) == 0;
    }
    g_mutex_lock(&lock);
    b->next = blocks;
    blocks = b;
    g_mutex_unlock(&lock);
    qemu_plugin_register_vcpu_tb_exec_inline(tb, QEMU_PLUGIN_INLINE_ADD_U64, &b->executions, 1);
    if (n_traced) {
        qemu_plugin_register_vcpu_tb_exec_cb(tb, on_block, QEMU_PLUGIN_CB_NO_REGS, b);
    }
}

static void write_profile(qemu_plugin_id_t id, void *data)
{
    (void)id, (void)data;
    GHashTable *totals = g_hash_table_new(g_str_hash, g_str_equal);
    for (struct block *b = blocks; b; b = b->next) {
        uint64_t *t = g_hash_table_lookup(totals, b->symbol);
        if (!t) {
            t = g_new0(uint64_t, 1);
            g_hash_table_insert(totals, (gpointer)b->symbol, t);
        }
        *t += b->n_insns * b->executions;
    }
    FILE *f = out_path ? fopen(out_path, "w") : stderr;
    if (!f) {
        fprintf(stderr, "symprofile: cannot write %s\n", out_path);
        return;
    }
    GHashTableIter it;
    gpointer key, value;
    g_hash_table_iter_init(&it, totals);
    while (g_hash_table_iter_next(&it, &key, &value)) {
        fprintf(f, "%" PRIu64 " %s\n", *(uint64_t *)value, (const char *)key);
    }
    g_hash_table_iter_init(&it, by_caller);
    while (g_hash_table_iter_next(&it, &key, &value)) {
        fprintf(f, "%" PRIu64 " %s\n", *(uint64_t *)value, (const char *)key);
    }
    if (f != stderr) {
        fclose(f);
    }
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc,
                                           char **argv)
{
    (void)info;
    for (int i = 0; i < argc; i++) {
        if (strncmp(argv[i], "out=", 4) == 0) {
            out_path = strdup(argv[i] + 4);
        } else if (strncmp(argv[i], "callers=", 8) == 0) {
            traced_names = g_strsplit(argv[i] + 8, ":", -1);
            n_traced = (int)g_strv_length(traced_names);
        } else {
            fprintf(stderr, "symprofile: unknown option %s\n", argv[i]);
            return -1;
        }
    }
    by_caller = g_hash_table_new(g_str_hash, g_str_equal);
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_atexit_cb(id, write_profile, NULL);
    return 0;
}
