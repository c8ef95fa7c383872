// What the protocol logic asks of a robot's hardware. The LeJOS mains implement it with
// motors and sensors; the CI harness with a simulation. Calls return at once; the body
// reports the end of each job through Program.completed(id, ok, reason).
package teamd.nxt.robot;

public interface Body {
  /** Drive to (x, y) cm; on arrival complete `id`. */
  void goTo(long id, double x, double y);
  /** Beep, stay `ms` milliseconds, complete `id`. */
  void attend(long id, long ms);
  void beep(long id);
  /** Run the search tour (rescuer); FOUND and SEARCH_END go through Program.say. */
  void startSearch(long id);
  /** Stop now: every job under way or queued fails with `reason`. */
  void stop(String reason, boolean onlySearch);
  boolean isRescuer();
}
