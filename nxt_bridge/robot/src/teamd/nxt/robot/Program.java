// The robot side of the teamd profile, as plain Java: answers HELLO and PING, acknowledges
// commands, runs each id once (CommandLedger), reports DONE/FAIL exactly once per id, and
// answers malformed input with ERR instead of dying (2012 defect 6). Thread-safe: the
// receiver thread calls receive(), the body's threads call completed() and say().
package teamd.nxt.robot;

public final class Program {
  private final String name;
  private final String role;
  private final long boot;
  private final Body body;
  private final CommandLedger ledger = new CommandLedger();
  private Sender sender;

  public Program(String name, String role, long boot, Body body) {
    this.name = name;
    this.role = role;
    this.boot = boot;
    this.body = body;
  }

  /** A new connection: the robot says HELLO first. */
  public synchronized void connected(Sender s) {
    sender = s;
    say(Protocol.hello(name, role, boot));
  }

  public synchronized void disconnected() { sender = null; }

  /** Sends if connected; reports written while disconnected are lost, as on LeJOS. */
  public synchronized void say(String message) {
    if (sender != null && !sender.send(message)) sender = null;
  }

  /** One writeUTF string from the PC. */
  public synchronized void receive(String text) {
    Protocol.PcMessage m;
    try {
      m = Protocol.parse(text);
    } catch (Protocol.Malformed e) {
      say(Protocol.error(e.getMessage()));
      return;
    }
    if (m.kind.equals("HELLO")) {
      ledger.session(m.session);
    } else if (m.kind.equals("PING")) {
      say(Protocol.pong(m.n));
    } else if (m.kind.equals("CMD")) {
      command(m);
    } else if (m.kind.equals("HALT")) {
      body.stop("halted: the PC left", false);  // teamd is leaving: motors off, tour ended
    }
  }

  /** The body finished job `id`. */
  public synchronized void completed(long id, boolean ok, String reason) {
    if (ledger.state(id) != CommandLedger.PENDING) return;  // never a second DONE (defect 2)
    ledger.complete(id, ok, reason);
    say(ok ? Protocol.done(id) : Protocol.fail(id, reason));
  }

  private void command(Protocol.PcMessage m) {
    int state = ledger.state(m.id);
    say(Protocol.ack(m.id));
    if (state == CommandLedger.DONE) { say(Protocol.done(m.id)); return; }
    if (state == CommandLedger.FAILED) { say(Protocol.fail(m.id, ledger.reason(m.id))); return; }
    if (state == CommandLedger.PENDING) return;  // a resend of a command under way
    ledger.add(m.id);
    if (m.verb.equals("GOTO")) {
      body.goTo(m.id, m.x, m.y);
    } else if (m.verb.equals("ATTEND")) {
      body.attend(m.id, m.ms);
    } else if (m.verb.equals("BEEP")) {
      body.beep(m.id);
    } else if (m.verb.equals("STOP")) {
      body.stop("stopped", false);
      completed(m.id, true, null);
    } else if (m.verb.equals("SEARCH_STOP")) {
      body.stop("stopped by SEARCH_STOP", true);
      completed(m.id, true, null);
    } else if (m.verb.equals("SEARCH_START")) {
      if (body.isRescuer()) body.startSearch(m.id);
      else completed(m.id, false, "not a rescuer");
    } else if (m.verb.equals("REMOVE")) {
      completed(m.id, false, "real sheets are removed by the operator");
    }
  }
}
