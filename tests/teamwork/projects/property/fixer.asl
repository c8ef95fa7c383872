// A fixer of the chain (hand), for tests that create their members with .create_agent.
role(hand).
{ include("worker.asl") }
