// A member that only knows the teamwork library (it is told the team, and dismissed).
{ include("teamwork.asl") }
