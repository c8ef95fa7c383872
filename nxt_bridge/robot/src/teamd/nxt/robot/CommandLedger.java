// The ids a robot has seen, so that a command resent after a reconnect takes effect once:
// pending ids are acknowledged again, completed ones answered with their outcome again.
// Bounded (the NXT has 64 KB): the bridge resends only what is outstanding, a few commands.
// A new bridge session token clears it. Thread-safe (synchronized).
package teamd.nxt.robot;

public final class CommandLedger {
  public static final int PENDING = 0, DONE = 1, FAILED = 2, UNKNOWN = -1;
  private static final int CAPACITY = 64;

  private final long[] ids = new long[CAPACITY];
  private final int[] states = new int[CAPACITY];
  private final String[] reasons = new String[CAPACITY];
  private int size = 0, next = 0;
  private String session = "";

  public synchronized void session(String token) {
    if (!token.equals(session)) {
      session = token;
      size = 0;
      next = 0;
    }
  }

  public synchronized int state(long id) {
    int i = find(id);
    return i < 0 ? UNKNOWN : states[i];
  }

  public synchronized String reason(long id) {
    int i = find(id);
    return i < 0 ? null : reasons[i];
  }

  public synchronized void add(long id) {
    ids[next] = id;
    states[next] = PENDING;
    reasons[next] = null;
    next = (next + 1) % CAPACITY;
    if (size < CAPACITY) size++;
  }

  public synchronized void complete(long id, boolean ok, String reason) {
    int i = find(id);
    if (i < 0) return;
    states[i] = ok ? DONE : FAILED;
    reasons[i] = reason;
  }

  private int find(long id) {
    for (int k = 0; k < size; k++) {
      if (ids[k] == id) return k;
    }
    return -1;
  }
}
