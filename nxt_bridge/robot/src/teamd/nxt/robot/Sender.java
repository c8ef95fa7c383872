// Where the robot's messages go: one writeUTF + flush each (DataOutputStream over the
// Bluetooth connection on the NXT, over a PACKET-framed socket in the CI harness).
package teamd.nxt.robot;

public interface Sender {
  /** Sends one message; false if the link is gone. */
  boolean send(String message);
}
