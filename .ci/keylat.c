/* Keystroke-to-screen latency under X, for .ci/keystroke.
   Usage: keylat N GAP_MS X Y W H
   Types N keys (x, and a space every fourth) into the focused window, GAP_MS apart. Each key's latency is
   the time from sending it (XTest) until the pixels of the screen region X,Y,W,H differ from before it,
   polled every half millisecond; 5 s without a change counts as 5000. Prints the latencies in ms.
   Built by .ci/keystroke; links libX11 and libXtst, whose one function is declared here because Debian
   ships its header only in libxtst-dev. */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

int XTestFakeKeyEvent(Display *, unsigned int, int, unsigned long);

static double now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

int main(int argc, char **argv) {
  if (argc != 7) {
    fprintf(stderr, "usage: keylat N GAP_MS X Y W H\n");
    return 2;
  }
  int n = atoi(argv[1]), gap = atoi(argv[2]);
  int x = atoi(argv[3]), y = atoi(argv[4]), w = atoi(argv[5]), h = atoi(argv[6]);
  Display *d = XOpenDisplay(NULL);
  if (!d) {
    fprintf(stderr, "keylat: can't open the display\n");
    return 1;
  }
  Window root = DefaultRootWindow(d);
  for (int i = 0; i < n; i++) {
    XImage *before = XGetImage(d, root, x, y, w, h, AllPlanes, ZPixmap);
    size_t bytes = (size_t)before->bytes_per_line * h;
    KeyCode k = XKeysymToKeycode(d, i % 4 ? XK_x : XK_space);
    double t0 = now_ms(), ms;
    XTestFakeKeyEvent(d, k, True, 0);
    XTestFakeKeyEvent(d, k, False, 0);
    XFlush(d);
    for (;;) {
      XImage *after = XGetImage(d, root, x, y, w, h, AllPlanes, ZPixmap);
      int same = memcmp(before->data, after->data, bytes) == 0;
      XDestroyImage(after);
      ms = now_ms() - t0;
      if (!same || ms > 5000) break;
      usleep(500);
    }
    XDestroyImage(before);
    printf("%.0f ", ms);
    fflush(stdout);
    usleep(gap * 1000);
  }
  printf("\n");
  XCloseDisplay(d);
  return 0;
}
