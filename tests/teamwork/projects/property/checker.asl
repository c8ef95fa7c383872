// The checker of the chain (gauge), for tests that create their members with .create_agent.
role(gauge).
{ include("worker.asl") }
