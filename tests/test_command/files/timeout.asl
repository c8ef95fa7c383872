{ include("test_assert.asl") }

@[test]
+!test_forever <- .print("waiting"); .wait(100000).

@[test, timeout(200)]
+!test_own_limit <- .wait(50000).

@[test]
+!test_quick <- !force_pass.
