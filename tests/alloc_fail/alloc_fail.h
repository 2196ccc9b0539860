/* alloc_fail.h: the allocation-failure injection of the test program
 * tether-allocfail (alloc_fail.c) and its sweep driver (alloc_sweep.c). */
#ifndef TT_ALLOC_FAIL_H
#define TT_ALLOC_FAIL_H

#include <stddef.h>
#include <stdint.h>

enum {
  ALLOC_FAIL_LEAK_STATUS = 70, /* the exit status of a run that leaked */
  ALLOC_FAIL_MAX_SITES = 4096  /* distinct call sites remembered */
};

/* What one run did, written by the run at its exit into memory shared
 * with the driver that forked it. */
typedef struct {
  unsigned long counted;        /* counted allocations */
  int failed;                   /* 1 when the armed allocation was reached */
  uintptr_t failed_site;        /* its caller */
  size_t leaked_blocks;         /* counted blocks live at exit */
  int libyaml_leak;             /* the one leak was libyaml's own (alloc_fail.c) */
  size_t site_count;            /* distinct sites, in a run that failed none */
  uintptr_t sites[ALLOC_FAIL_MAX_SITES];
} alloc_fail_outcome;

/* Makes the n-th counted allocation from now fail (and every later one
 * when persistently); n = 0 fails none.  The run's outcome goes to
 * *shared at exit when shared is not NULL. */
void alloc_fail_arm(unsigned long n, int persistently, alloc_fail_outcome *shared);

/* OBJECT+0xOFFSET of a code address, into text. */
void alloc_fail_describe_site(uintptr_t site, char *text, size_t size);

/* Runs the command once for every n (alloc_sweep.c).  Returns the exit
 * status of the whole sweep, 0 when every run was clean; or -1 in each
 * forked run, which is armed and goes on to main. */
int alloc_sweep_drive(int persistently);

#endif
