// How busy this core's host is, as two loops timed back to back (about 0.1 s together):
//   "wide":  six integer xorshift chains, about 3-4 instructions a cycle: a thread of
//            another tenant on the same physical core (SMT) slows it, as it slows any
//            high-IPC loop (this project's sampler is one);
//   "chain": eight multiply-add chains in f64, bound by the multiply-add latency, which a
//            sibling thread barely touches (thinks' header, bound by memory latency, is one).
// It prints one JSON line with both times in ns per iteration and their quotient, `busy`:
// 1.01-1.05 on a quiet core of the 2-core AMD EPYC VM it was written on, 1.1-1.45 at times
// when this project's sampler ran up to 2x slower and the peer did not. The VM's other CPU
// does not move it (a loop there left it at 1.01-1.07), so what moves it is outside the VM.
// It reads no memory past L1, so a cache-hungry neighbour does not show in it.
// Build: cc -O2 -fno-tree-vectorize scripts/host_noise.c -o target/host_noise
// Usage: host_noise [REPS] (default 3; each figure is the median of REPS).
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

static volatile uint64_t sink_u;
static volatile double sink_f;

static double wide(long n) {
  uint64_t a = 1, b = 2, c = 3, d = 4, e = 5, f = 6;
  double t = now();
  for (long i = 0; i < n; i++) {
    a ^= a << 13; a ^= a >> 7;
    b ^= b << 17; b += a;
    c ^= c >> 9;  c += b;
    d ^= d << 5;  d += c;
    e += d ^ a;   f ^= e >> 3;
  }
  t = now() - t;
  sink_u = a + b + c + d + e + f;
  return t * 1e9 / (double)n;
}

static double chain(long n) {
  volatile double vm = 0.999999, vc = 1e-9;
  double m = vm, c = vc, x0 = 1, x1 = 2, x2 = 3, x3 = 4, x4 = 5, x5 = 6, x6 = 7, x7 = 8;
  double t = now();
  for (long i = 0; i < n; i++) {
    x0 = x0 * m + c; x1 = x1 * m + c; x2 = x2 * m + c; x3 = x3 * m + c;
    x4 = x4 * m + c; x5 = x5 * m + c; x6 = x6 * m + c; x7 = x7 * m + c;
  }
  t = now() - t;
  sink_f = x0 + x1 + x2 + x3 + x4 + x5 + x6 + x7;
  return t * 1e9 / (double)n;
}

int main(int argc, char** argv) {
  int reps = argc > 1 ? atoi(argv[1]) : 3;
  if (reps < 1 || reps > 99) {
    fprintf(stderr, "host_noise: REPS must be 1 to 99, got %s\n", argv[1]);
    return 2;
  }
  double w[99], c[99];
  for (int r = 0; r < reps; r++) {
    w[r] = wide(20000000);
    c[r] = chain(10000000);
  }
  qsort(w, reps, sizeof(double), cmp);
  qsort(c, reps, sizeof(double), cmp);
  double wm = w[reps / 2], cm = c[reps / 2];
  printf("{\"wide_ns\":%.3f,\"chain_ns\":%.3f,\"busy\":%.2f}\n", wm, cm, wm / cm);
  return 0;
}
