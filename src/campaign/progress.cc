#include "campaign/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace tacsim::app {

std::string FormatDuration(double seconds) {
  char text[32];
  if (seconds < 60.0) {
    std::snprintf(text, sizeof(text), "%.0f s", seconds);
  } else {
    const long s = std::lround(seconds);
    std::snprintf(text, sizeof(text), "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

Progress::Progress(int total, int jobs, bool quiet, std::ostream* out, std::string who)
    : who_(std::move(who)),
      total_(total),
      jobs_(jobs),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      out_(out),
      start_(std::chrono::steady_clock::now()) {}

std::string Progress::Counts() const {
  char text[96];
  std::snprintf(text, sizeof(text), "[%d/%d] %d failed, %d running", done_, total_, failed_,
                running_);
  return text;
}

std::string Progress::Eta() const {
  if (done_ == 0) return "ETA ?";
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // finished runs so far set the pace; the pool keeps `jobs_` busy
  return "ETA " + FormatDuration(elapsed / done_ * (total_ - done_));
}

void Progress::Started(const std::string& dir) {
  ++running_;
  if (quiet_ || !tty_) return;
  *out_ << "\r\033[K" << Counts() << ", " << Eta() << "  started " << dir << std::flush;
}

void Progress::Finished(const RunOutcome& outcome) {
  --running_;
  Done(outcome, "");
}

void Progress::FinishedElsewhere(const RunOutcome& outcome) {
  Done(outcome, " (run by another runner)");
}

void Progress::Note(const std::string& text) {
  if (quiet_) return;
  *out_ << (tty_ ? "\r\033[K" : "") << who_ << ": " << text << "\n" << std::flush;
}

void Progress::Done(const RunOutcome& outcome, const std::string& note) {
  ++done_;
  if (!outcome.ok) ++failed_;
  if (quiet_) return;
  char time[32];
  std::snprintf(time, sizeof(time), "%.1f s", outcome.wall_time_s);
  std::string verdict = outcome.ok ? "ok" : "FAILED (" + outcome.reason + ")";
  if (outcome.ok && !outcome.MissionCompleted()) verdict += ", MISSION " + outcome.mission_outcome;
  const std::string what = outcome.dir + " " + verdict + " " + time + note;
  if (tty_) {
    // failures stay on screen, successes are overdrawn
    if (!outcome.MissionCompleted()) *out_ << "\r\033[K" << who_ << ": " << what << "\n";
    *out_ << "\r\033[K" << Counts() << ", " << Eta() << "  done " << outcome.dir << std::flush;
  } else {
    *out_ << who_ << ": " << Counts() << ", " << Eta() << ": " << what << "\n" << std::flush;
  }
}

void Progress::Close() {
  if (!quiet_ && tty_) *out_ << "\r\033[K" << std::flush;
}

}  // namespace tacsim::app
