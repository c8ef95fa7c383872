// Rescuer: starts at (20, 20, 0) like the 2012 robot; tours on SEARCH_START.
public class RescuerMain {
  public static void main(String[] args) { RobotMain.run("Rescuer", true, 20, 20); }
}
