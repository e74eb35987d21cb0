#pragma once
// How many of the threads a run was given it uses in its next window of steps, decided from
// how long the last window's team waited for cores (TeamGovernor measures it). A step
// synchronises its threads several times; where another process holds a core, a descheduled
// thread stops the others at the next synchronisation for its time slice (milliseconds, against
// steps of 0.1-10 ms), so that 2 threads beside one busy process ran at half the rate of 1
// (bench/README.md). Which thread does which particle never changes a result, so the team may
// change between any two steps. Rules:
// - the cores are shared when the team's threads together waited for a core for at least
//   `shared` of the window (0 when each has a core) while other processes ran on the machine for
//   at least `shared` cores' worth of it (the team's own threads can wait for each other's core
//   where the kernel puts a woken thread beside its waker: giving up a thread is no cure for
//   that, and a quiet machine showed such waits of 0.1-0.4 in a few windows a minute): the team
//   then, once that held for `patience` windows in a row (a short process, a few tenths of a
//   second, is not worth the slower rate of a smaller team until the next try), gives up a
//   thread per core's worth of the smaller of the two (at least one), down to one;
// - a smaller team tries one thread more as soon as a window finds the other processes gone
//   (their CPU time below `shared`), else after `first_probe` seconds; a try that waits too goes
//   back, and the next waits twice as long (up to `last_probe`: where the others run on cores
//   the team does not need, only a try tells), so that a lasting competitor costs a try at the
//   slower rate every minute, and a departed one is noticed in the next window.
#include <algorithm>
#include <cmath>

namespace rheodrum {

struct TeamWindow {
  double wall_seconds = 0;    // the window's length
  double waited_seconds = 0;  // the run delay summed over the team's threads
  double others_seconds = 0;  // CPU time of the machine's other processes
};

class TeamPolicy {
 public:
  static constexpr double shared = 0.25;      // cores' worth of waiting, and of other processes
  static constexpr int patience = 2;          // windows
  static constexpr double first_probe = 4.0;  // seconds
  static constexpr double last_probe = 64.0;

  explicit TeamPolicy(int requested) : requested_(std::max(1, requested)), team_(requested_), settled_(team_) {}

  int requested() const { return requested_; }
  int team() const { return team_; }          // for the next window
  bool probing() const { return probing_; }   // the next window tries one thread more
  int settled() const { return settled_; }    // the team outside tries

  // After a window run at team() threads: the team for the next.
  int decide(const TeamWindow& w) {
    const double waited = w.wall_seconds > 0 ? std::min(w.waited_seconds, w.others_seconds) / w.wall_seconds : 0;
    const bool contended = waited >= shared;
    if (probing_) {
      probing_ = false;
      if (contended) {
        team_ = settled_;
        probe_every_ = std::min(2 * probe_every_, last_probe);
      } else {
        settled_ = team_;
        probe_every_ = first_probe;
      }
      since_change_ = 0;
      return team_;
    }
    contended_for_ = contended ? contended_for_ + 1 : 0;
    if (contended_for_ >= patience && team_ > 1) {
      contended_for_ = 0;
      team_ = std::max(1, team_ - std::max(1, static_cast<int>(std::lround(waited))));
      settled_ = team_;
      since_change_ = 0;
      return team_;
    }
    since_change_ += w.wall_seconds;
    const bool others_gone = w.others_seconds < shared * w.wall_seconds;
    if (team_ < requested_ && (others_gone || since_change_ >= probe_every_)) {
      probing_ = true;
      ++team_;
    }
    return team_;
  }

 private:
  int requested_, team_, settled_;
  bool probing_ = false;
  int contended_for_ = 0;    // windows in a row
  double since_change_ = 0;  // seconds at the settled team since it was last decided
  double probe_every_ = first_probe;
};

}  // namespace rheodrum
