// Doctor: Doctor1 starts at (20, 100, 0); for Doctor2 change the name and start to (20, 200).
public class DoctorMain {
  public static void main(String[] args) { RobotMain.run("Doctor1", false, 20, 100); }
}
