// The Body of a real NXT (LeJOS NXJ 0.9.1): DifferentialPilot + odometry, ultrasonic on S2,
// touch on S3, HiTechnic colour sensor on S4, motors B (left) and A (right), as the 2012
// robots were built. One job at a time on its own thread; an obstacle within 25 cm stops the
// robot for 4 s, then it sidesteps and RESUMES its way (2012 defect 1 fixed).
// Built with nxjc; not compiled in CI (no LeJOS classes there): see docs/robots.md.
import lejos.nxt.Button;
import lejos.nxt.Motor;
import lejos.nxt.SensorPort;
import lejos.nxt.Sound;
import lejos.nxt.TouchSensor;
import lejos.nxt.UltrasonicSensor;
import lejos.nxt.addon.ColorHTSensor;
import lejos.robotics.navigation.DifferentialPilot;
import lejos.robotics.localization.OdometryPoseProvider;
import lejos.robotics.navigation.Pose;
import teamd.nxt.robot.Body;
import teamd.nxt.robot.Program;
import teamd.nxt.robot.Protocol;

public class NxtBody implements Body, Runnable {
  static final float[][] TOUR = {{170, 30}, {170, 210}, {50, 200}, {160, 150}, {170, 220}};
  static final String[] COLOURS = {"Red", "Green", "Blue", "Yellow", "Navy", "Orange", "White",
      "Black", "Pink", "Gray", "Light gray", "Dark Gray", "Cyan"};

  final DifferentialPilot pilot = new DifferentialPilot(3.25f, 19.8f, Motor.B, Motor.A);
  final OdometryPoseProvider pose = new OdometryPoseProvider(pilot);
  final UltrasonicSensor sonar = new UltrasonicSensor(SensorPort.S2);
  final TouchSensor touch = new TouchSensor(SensorPort.S3);
  final ColorHTSensor colour = new ColorHTSensor(SensorPort.S4);
  final boolean rescuer;
  Program program;

  private final long[] ids = new long[16];
  private final int[] kinds = new int[16];
  private final float[][] args = new float[16][2];
  private int head = 0, size = 0;
  private volatile boolean cancel = false;
  private volatile boolean cancelSearchOnly = false;
  private volatile String cancelReason = null;

  NxtBody(boolean rescuer, float x, float y, float heading) {
    this.rescuer = rescuer;
    pose.setPose(new Pose(x, y, heading));
    pilot.setTravelSpeed(18);
    pilot.setRotateSpeed(90);
  }

  public synchronized void goTo(long id, double x, double y) { queue(id, 0, (float) x, (float) y); }
  public synchronized void attend(long id, long ms) { queue(id, 1, ms, 0); }
  public synchronized void beep(long id) { queue(id, 2, 0, 0); }
  public synchronized void startSearch(long id) { queue(id, 3, 0, 0); }
  public boolean isRescuer() { return rescuer; }

  public void stop(String reason, boolean onlySearch) {
    synchronized (this) {
      // Queued jobs fail now; the running one fails when it notices `cancel`.
      int kept = 0;
      for (int k = 0; k < size; k++) {
        int i = (head + k) % ids.length;
        if (k > 0 && (!onlySearch || kinds[i] == 3)) program.completed(ids[i], false, reason);
        else if (k > 0) kept++;
      }
      size = size > 0 ? 1 + kept : 0;  // simplification: kept jobs stay behind the current one
      cancelReason = reason;
      cancelSearchOnly = onlySearch;
      cancel = true;
      notifyAll();
    }
    if (!onlySearch) pilot.stop();
  }

  private void queue(long id, int kind, float a, float b) {
    if (size == ids.length) { program.completed(id, false, "robot queue full"); return; }
    int i = (head + size++) % ids.length;
    ids[i] = id; kinds[i] = kind; args[i][0] = a; args[i][1] = b;
    notifyAll();
  }

  public void run() {
    while (!Button.ESCAPE.isDown()) {
      long id; int kind; float a, b;
      synchronized (this) {
        while (size == 0) { try { wait(); } catch (InterruptedException e) { return; } }
        id = ids[head]; kind = kinds[head]; a = args[head][0]; b = args[head][1];
        cancel = false;
      }
      boolean ok = true;
      if (kind == 0) ok = drive(a, b, false);
      else if (kind == 1) { Sound.beep(); ok = sleep((long) a); }
      else if (kind == 2) Sound.beep();
      else if (kind == 3) ok = tour();
      synchronized (this) { head = (head + 1) % ids.length; size--; }
      if (ok) program.completed(id, true, null);
      else program.completed(id, false, cancelReason == null ? "unreachable" : cancelReason);
      Pose p = pose.getPose();
      program.say(Protocol.pose(p.getX(), p.getY(), p.getHeading()));
    }
  }

  private boolean cancelled(boolean searching) { return cancel && (searching || !cancelSearchOnly); }

  private boolean sleep(long ms) {
    long end = System.currentTimeMillis() + ms;
    while (System.currentTimeMillis() < end) {
      if (cancelled(false)) return false;
      try { Thread.sleep(50); } catch (InterruptedException e) { return false; }
    }
    return true;
  }

  private boolean tour() {
    for (int w = 0; w < TOUR.length; w++) {
      if (!drive(TOUR[w][0], TOUR[w][1], true) && cancelled(true)) return false;
    }
    program.say("SEARCH_END");
    return true;
  }

  // Drives to (x, y); on the way polls colour (search) and avoids obstacles, then resumes.
  private boolean drive(float x, float y, boolean searching) {
    int detours = 0;
    long nextColour = 0;
    while (true) {
      if (cancelled(searching)) { pilot.stop(); return false; }
      Pose p = pose.getPose();
      float dist = p.distanceTo(new lejos.geom.Point(x, y));
      if (dist < 2) { pilot.stop(); return true; }
      pilot.rotate(normalize(p.angleTo(new lejos.geom.Point(x, y)) - p.getHeading()));
      pilot.travel(Math.min(dist, 10), true);
      while (pilot.isMoving()) {
        if (searching && System.currentTimeMillis() >= nextColour) {
          nextColour = System.currentTimeMillis() + 500;
          reportColour();
        }
        int us = sonar.getDistance();
        if (touch.isPressed()) {
          pilot.stop();
          program.say("BUMP");
          pilot.travel(-10);
          pilot.rotate(Math.random() < 0.5 ? 90 + 45 * Math.random() : -135 - 45 * Math.random());
          if (++detours > 6) return false;
          break;
        }
        if (us <= 25 && us + 8 < dist) {
          pilot.stop();
          program.say(Protocol.obstacle(us));
          sleep(4000);
          if (sonar.getDistance() <= 25) {
            pilot.rotate(90);
            pilot.travel(30);
            if (++detours > 6) return false;
          }
          break;  // resume towards the target
        }
        if (cancelled(searching)) { pilot.stop(); return false; }
      }
    }
  }

  private int nextKey = 1;
  private final float[][] seen = new float[32][2];
  private int seenCount = 0;

  // A sheet seen within 25 cm of one already reported is the same sheet (same key).
  private void reportColour() {
    int id = colour.getColorID();
    if (id < 0 || id >= COLOURS.length || id == 6 || id == 7) return;  // no sheet, table, edge
    Pose p = pose.getPose();
    for (int k = 0; k < seenCount; k++) {
      if (Math.abs(seen[k][0] - p.getX()) < 25 && Math.abs(seen[k][1] - p.getY()) < 25) return;
    }
    if (seenCount < seen.length) { seen[seenCount][0] = p.getX(); seen[seenCount][1] = p.getY(); seenCount++; }
    program.say(Protocol.found(nextKey++, Math.round(p.getX()), Math.round(p.getY()), COLOURS[id]));
  }

  private static float normalize(float d) {
    while (d > 180) d -= 360;
    while (d <= -180) d += 360;
    return d;
  }
}
