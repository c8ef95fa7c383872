// The LeJOS NXJ 0.9.1 program for a teamd robot: wait for the PC (Bluetooth, PACKET mode,
// PIN 1234), serve one connection, wait for the next. Heartbeat and protocol logic live in
// the plain-Java teamd.nxt.robot.Program; this class only owns the connection.
// Upload one of RescuerMain / DoctorMain (docs/robots.md).
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import lejos.nxt.LCD;
import lejos.nxt.comm.Bluetooth;
import lejos.nxt.comm.NXTConnection;
import teamd.nxt.robot.Program;
import teamd.nxt.robot.Sender;

public class RobotMain {
  static void run(String name, boolean rescuer, float x, float y) {
    NxtBody body = new NxtBody(rescuer, x, y, 0);
    // A new boot number each start tells the bridge this program restarted.
    Program program = new Program(name, rescuer ? "rescuer" : "doctor",
        (long) (Math.random() * 1000000), body);
    body.program = program;
    Thread worker = new Thread(body);
    worker.setDaemon(true);
    worker.start();
    while (true) {
      LCD.drawString(name + " waiting  ", 0, 0);
      NXTConnection connection = Bluetooth.waitForConnection(0, NXTConnection.PACKET);
      if (connection == null) continue;
      LCD.drawString(name + " connected", 0, 0);
      final DataOutputStream out = connection.openDataOutputStream();
      DataInputStream in = connection.openDataInputStream();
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
      } catch (IOException e) {
        // end of stream (the PC's 00 00) or link lost: wait for the next connection
      }
      program.disconnected();
      connection.close();
    }
  }
}
