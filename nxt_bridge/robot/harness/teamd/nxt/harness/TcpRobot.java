// CI stand-in for an NXT: the plain-Java robot Program behind a TCP socket that frames bytes
// exactly as LeJOS PACKET mode does (2-byte little-endian length, 254-byte flush buffer,
// 00 00 = end of stream), read and written with java.io's own DataInputStream /
// DataOutputStream. The body is simulated (jobs take a few milliseconds).
//   java teamd.nxt.harness.TcpRobot --name Doctor1 --role doctor [--connections N]
// Prints "listening on tcp://127.0.0.1:PORT", serves N connections one at a time, exits.
package teamd.nxt.harness;

import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.util.ArrayDeque;

import teamd.nxt.robot.Body;
import teamd.nxt.robot.Program;
import teamd.nxt.robot.Sender;

public final class TcpRobot {
  /** LeJOS PACKET output: buffers up to 254 bytes, each flush leaves as packets. */
  static final class PacketOutput extends OutputStream {
    private final OutputStream out;
    private final byte[] buf = new byte[254];
    private int n = 0;
    PacketOutput(OutputStream out) { this.out = out; }
    @Override public void write(int b) throws IOException {
      if (n == buf.length) flush();
      buf[n++] = (byte) b;
    }
    @Override public void flush() throws IOException {
      if (n == 0) return;
      out.write(n & 0xFF);
      out.write(n >> 8);
      out.write(buf, 0, n);
      out.flush();
      n = 0;
    }
    void endOfStream() throws IOException {
      flush();
      out.write(0);
      out.write(0);
      out.flush();
    }
  }

  /** LeJOS PACKET input: joins payloads; 00 00 ends the stream for good. */
  static final class PacketInput extends InputStream {
    private final InputStream in;
    private int remaining = 0;
    private boolean ended = false;
    PacketInput(InputStream in) { this.in = in; }
    @Override public int read() throws IOException {
      while (remaining == 0) {
        if (ended) return -1;
        int lo = in.read(), hi = in.read();
        if (lo < 0 || hi < 0) { ended = true; return -1; }
        remaining = lo | (hi << 8);
        if (remaining == 0) ended = true;
      }
      int b = in.read();
      if (b < 0) { ended = true; return -1; }
      remaining--;
      return b;
    }
  }

  /** Jobs run one after another on a worker thread, a few milliseconds each. */
  static final class SimBody implements Body, Runnable {
    private final boolean rescuer;
    private final ArrayDeque<long[]> jobs = new ArrayDeque<>();  // {id, kind, ms}
    Program program;
    SimBody(boolean rescuer) { this.rescuer = rescuer; }
    public synchronized void goTo(long id, double x, double y) { queue(id, 0, 30); }
    public synchronized void attend(long id, long ms) { queue(id, 1, Math.min(ms, 50)); }
    public synchronized void beep(long id) { queue(id, 2, 5); }
    public synchronized void startSearch(long id) { queue(id, 3, 50); }
    public boolean isRescuer() { return rescuer; }
    public void stop(String reason, boolean onlySearch) {
      long[][] dropped;
      synchronized (this) {
        ArrayDeque<long[]> kept = new ArrayDeque<>();
        ArrayDeque<long[]> gone = new ArrayDeque<>();
        for (long[] j : jobs) (onlySearch && j[1] != 3 ? kept : gone).add(j);
        jobs.clear();
        jobs.addAll(kept);
        dropped = gone.toArray(new long[0][]);
      }
      for (long[] j : dropped) program.completed(j[0], false, reason);
    }
    private void queue(long id, long kind, long ms) {
      jobs.add(new long[] {id, kind, ms});
      notifyAll();
    }
    public void run() {
      while (true) {
        long[] job;
        synchronized (this) {
          while (jobs.isEmpty()) {
            try { wait(); } catch (InterruptedException e) { return; }
          }
          job = jobs.peek();
        }
        try { Thread.sleep(job[2]); } catch (InterruptedException e) { return; }
        boolean still;
        synchronized (this) { still = jobs.peek() == job; if (still) jobs.poll(); }
        if (!still) continue;  // stopped meanwhile
        if (job[1] == 3) {
          program.say("FOUND 1 57 123 Red");
          program.say("SEARCH_END");
        }
        program.completed(job[0], true, null);
      }
    }
  }

  public static void main(String[] args) throws IOException {
    String name = "Doctor1", role = "doctor";
    int connections = 1;
    for (int i = 0; i + 1 < args.length; i += 2) {
      if (args[i].equals("--name")) name = args[i + 1];
      else if (args[i].equals("--role")) role = args[i + 1];
      else if (args[i].equals("--connections")) connections = Integer.parseInt(args[i + 1]);
    }
    SimBody body = new SimBody(role.equals("rescuer"));
    Program program = new Program(name, role, 42, body);
    body.program = program;
    Thread worker = new Thread(body);
    worker.setDaemon(true);
    worker.start();
    try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getByName("127.0.0.1"))) {
      System.out.println("listening on tcp://127.0.0.1:" + server.getLocalPort());
      System.out.flush();
      for (int c = 0; c < connections; c++) {
        try (Socket socket = server.accept()) {
          socket.setTcpNoDelay(true);
          final PacketOutput packets = new PacketOutput(socket.getOutputStream());
          final DataOutputStream out = new DataOutputStream(packets);
          DataInputStream in = new DataInputStream(new PacketInput(socket.getInputStream()));
          program.connected(new Sender() {
            public boolean send(String message) {
              synchronized (out) {
                try {
                  out.writeUTF(message);
                  out.flush();
                  return true;
                } catch (IOException e) {
                  return false;
                }
              }
            }
          });
          try {
            while (true) program.receive(in.readUTF());
          } catch (EOFException e) {
            // the PC sent 00 00 or closed
          } catch (IOException e) {
            // link lost
          }
          program.disconnected();
          try { synchronized (out) { packets.endOfStream(); } } catch (IOException e) { /* gone */ }
        }
      }
    }
  }
}
