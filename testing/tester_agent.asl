// Stands in for Jason's tester_agent.asl under `teamd test` when that file is not found:
// the assertions only. `teamd test` itself finds the @[test] plans and runs each in a
// fresh agent (Jason's tester runs them one after another in one agent, reporting to a
// test_manager agent; neither is needed here). See docs/testing.md.
{ include("test_assert.asl") }
