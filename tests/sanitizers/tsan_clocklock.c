/* pthread_mutex_clocklock for ThreadSanitizer builds (make test-tsan; README.md, "Fuzzing
 * and sanitizers"). Linked into every executable of a LANEGEO_SANITIZE=thread build only
 * (cmake/LanegeoSanitizers.cmake), never into a release build.
 *
 * Why: clang-14's TSan runtime has no interceptor for glibc's pthread_mutex_clocklock, which
 * libstdc++ 12 calls for std::timed_mutex::try_lock_until on the steady clock. Fast DDS 2.9
 * locks its TimedMutex / RecursiveTimedMutex that way (libfastrtps imports
 * pthread_mutex_clocklock), so TSan never saw those locks, only their unlocks: "unlock of an
 * unlocked mutex" at every participant and writer, and any data those mutexes guard looked
 * unguarded. This definition, exported by the executable because libfastrtps refers to it,
 * takes the lock through pthread_mutex_timedlock, which TSan intercepts; the deadline on
 * `clock` becomes the same remaining time on CLOCK_REALTIME. */
#define _GNU_SOURCE
#include <errno.h>
#include <pthread.h>
#include <time.h>

static const long kNanosPerSecond = 1000000000L;

int pthread_mutex_clocklock(pthread_mutex_t* mutex, clockid_t clock, const struct timespec* abstime) {
  if (clock == CLOCK_REALTIME) return pthread_mutex_timedlock(mutex, abstime);
  struct timespec now_clock, deadline;
  if (clock_gettime(clock, &now_clock) != 0 || clock_gettime(CLOCK_REALTIME, &deadline) != 0) return EINVAL;
  deadline.tv_sec += abstime->tv_sec - now_clock.tv_sec;
  deadline.tv_nsec += abstime->tv_nsec - now_clock.tv_nsec;
  if (deadline.tv_nsec < 0) {
    deadline.tv_nsec += kNanosPerSecond;
    deadline.tv_sec -= 1;
  } else if (deadline.tv_nsec >= kNanosPerSecond) {
    deadline.tv_nsec -= kNanosPerSecond;
    deadline.tv_sec += 1;
  }
  return pthread_mutex_timedlock(mutex, &deadline);
}
