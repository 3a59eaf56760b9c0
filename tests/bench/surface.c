/* Baseline for `npm run bench`: Figure 5's error surface as a plain C loop, the same formula as
   errorSurface in src/math/pixel-error.ts (no symmetry), compiled with gcc -O3. Prints ms per surface. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

int main(int argc, char **argv) {
  int n = argc > 1 ? atoi(argv[1]) : 1024, reps = argc > 2 ? atoi(argv[2]) : 15;
  double le = 90, r = 10, f = 4, D = M_PI / 180;
  float *z = malloc(sizeof(float) * n * n);
  double *cp = malloc(sizeof(double) * n), *sp = malloc(sizeof(double) * n);
  double best = 1e30, checksum = 0;
  for (int rep = 0; rep < reps; rep++) {
    double t0 = now_ms();
    double a = le * D, lx = -sin(a), lz = cos(a), hx = -sin(a / 2), hz = cos(a / 2);
    for (int i = 0; i < n; i++) {
      cp[i] = cos(180.0 * i / (n - 1) * D);
      sp[i] = sin(180.0 * i / (n - 1) * D);
    }
    for (int j = 0; j < n; j++) {
      double st = sin(180.0 * j / (n - 1) * D);
      for (int i = 0; i < n; i++) {
        double nx = -st * cp[i], nz = st * sp[i];
        double nl = nx * lx + nz * lz;
        double re = 2 * nz * nl - lz, nh = nx * hx + nz * hz;
        z[j * n + i] = (float)(255 * (pow(fmax(re, 0), r) - pow(fmax(nh, 0), f * r)));
      }
    }
    double t = now_ms() - t0;
    if (t < best) best = t;
    checksum += z[(n / 3) * n + n / 4];
  }
  printf("{\"ms\": %.3f, \"n\": %d, \"checksum\": %.6f}\n", best, n, checksum / reps);
  return 0;
}
