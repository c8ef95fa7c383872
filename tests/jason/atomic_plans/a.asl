!one.
!two.
@a1[atomic] +!one <- .print("one a"); .print("one b"); .print("one c").
+!two <- .print("two a"); .print("two b"); .print("two c").
