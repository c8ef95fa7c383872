// The teamd profile (docs/nxt-protocol.md) in plain Java: strict parsing of what the PC
// sends, formatting of what the robot says. No LeJOS imports: it runs under the JDK in CI
// and under LeJOS NXJ 0.9.1 on the robot (only java.lang is used).
package teamd.nxt.robot;

public final class Protocol {
  public static final int VERSION = 1;

  private Protocol() {}

  /** A parsed PC message. kind: HELLO, CMD, PING, PONG, HALT. */
  public static final class PcMessage {
    public String kind;
    public String session;    // HELLO
    public long id;           // CMD
    public String verb;       // CMD: GOTO STOP BEEP ATTEND SEARCH_START SEARCH_STOP REMOVE
    public double x, y;       // GOTO
    public long ms;           // ATTEND
    public int key;           // REMOVE
    public long n;            // PING / PONG
  }

  /** Thrown for malformed input; the robot answers ERR and keeps reading. */
  public static final class Malformed extends Exception {
    private static final long serialVersionUID = 1L;
    public Malformed(String why) { super(why); }
  }

  public static PcMessage parse(String text) throws Malformed {
    for (int i = 0; i < text.length(); i++) {
      char c = text.charAt(i);
      if (c < 0x20 || c > 0x7E) throw new Malformed("non-printable character");
    }
    String[] t = split(text);
    PcMessage m = new PcMessage();
    m.kind = t[0];
    if (t[0].equals("HELLO")) {
      want(t, 3, text);
      m.session = t[1];
      unsigned(t[2], text);
    } else if (t[0].equals("HALT")) {
      want(t, 1, text);
    } else if (t[0].equals("PING") || t[0].equals("PONG")) {
      want(t, 2, text);
      m.n = unsigned(t[1], text);
    } else if (t[0].equals("CMD")) {
      if (t.length < 3) throw new Malformed("'" + text + "': CMD needs an id and a verb");
      m.id = unsigned(t[1], text);
      m.verb = t[2];
      int args = t.length - 3;
      if (m.verb.equals("GOTO") && args == 2) {
        m.x = decimal(t[3], text);
        m.y = decimal(t[4], text);
      } else if (m.verb.equals("ATTEND") && args == 1) {
        m.ms = unsigned(t[3], text);
      } else if (m.verb.equals("REMOVE") && args == 1) {
        m.key = (int) unsigned(t[3], text);
      } else if (args != 0 || !(m.verb.equals("STOP") || m.verb.equals("BEEP")
          || m.verb.equals("SEARCH_START") || m.verb.equals("SEARCH_STOP"))) {
        throw new Malformed("'" + text + "': unknown command or wrong number of fields");
      }
    } else {
      throw new Malformed("'" + text + "': unknown message");
    }
    return m;
  }

  public static String hello(String name, String role, long boot) {
    return "HELLO " + name + " " + role + " " + VERSION + " " + boot;
  }
  public static String ack(long id) { return "ACK " + id; }
  public static String done(long id) { return "DONE " + id; }
  public static String fail(long id, String reason) { return "FAIL " + id + " " + reason; }
  public static String found(int key, double x, double y, String colour) {
    return "FOUND " + key + " " + decimal(x) + " " + decimal(y) + " " + colour;
  }
  public static String pose(double x, double y, double h) {
    return "POSE " + decimal(x) + " " + decimal(y) + " " + decimal(h);
  }
  public static String obstacle(double cm) { return "OBSTACLE " + decimal(cm); }
  public static String pong(long n) { return "PONG " + n; }
  public static String error(String why) {
    StringBuffer b = new StringBuffer("ERR ");
    for (int i = 0; i < why.length() && i < 200; i++) {
      char c = why.charAt(i);
      b.append(c >= 0x20 && c <= 0x7E ? c : '?');
    }
    return b.toString();
  }

  /** Integral values as integers, others with one decimal, like the bridge. */
  public static String decimal(double v) {
    long tenths = Math.round(v * 10);
    String sign = tenths < 0 ? "-" : "";
    long a = Math.abs(tenths);
    if (a % 10 == 0) return a == 0 ? "0" : sign + (a / 10);
    return sign + (a / 10) + "." + (a % 10);
  }

  private static String[] split(String text) throws Malformed {
    int n = 1;
    for (int i = 0; i < text.length(); i++) if (text.charAt(i) == ' ') n++;
    String[] out = new String[n];
    int start = 0, k = 0;
    for (int i = 0; i <= text.length(); i++) {
      if (i == text.length() || text.charAt(i) == ' ') {
        if (i == start) throw new Malformed("'" + text + "': empty field");
        out[k++] = text.substring(start, i);
        start = i + 1;
      }
    }
    return out;
  }

  private static void want(String[] t, int n, String text) throws Malformed {
    if (t.length != n) throw new Malformed("'" + text + "': wrong number of fields");
  }

  private static long unsigned(String s, String text) throws Malformed {
    if (s.length() == 0 || s.length() > 10) throw new Malformed("'" + text + "': bad number");
    long v = 0;
    for (int i = 0; i < s.length(); i++) {
      char c = s.charAt(i);
      if (c < '0' || c > '9') throw new Malformed("'" + text + "': bad number");
      v = v * 10 + (c - '0');
    }
    if (v > 0xFFFFFFFFL) throw new Malformed("'" + text + "': number too big");
    return v;
  }

  private static double decimal(String s, String text) throws Malformed {
    int i = 0;
    boolean neg = false;
    if (i < s.length() && s.charAt(i) == '-') { neg = true; i++; }
    int intDigits = 0, fracDigits = 0;
    double v = 0;
    while (i < s.length() && Character.isDigit(s.charAt(i))) { v = v * 10 + (s.charAt(i) - '0'); i++; intDigits++; }
    if (intDigits == 0 || intDigits > 7) throw new Malformed("'" + text + "': bad decimal");
    if (i < s.length() && s.charAt(i) == '.') {
      i++;
      double scale = 0.1;
      while (i < s.length() && Character.isDigit(s.charAt(i))) { v += (s.charAt(i) - '0') * scale; scale /= 10; i++; fracDigits++; }
      if (fracDigits == 0 || fracDigits > 6) throw new Malformed("'" + text + "': bad decimal");
    }
    if (i != s.length()) throw new Malformed("'" + text + "': bad decimal");
    return neg ? -v : v;
  }
}
