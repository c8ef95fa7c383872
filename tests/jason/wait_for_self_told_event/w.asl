!start.
!tellme.
+!start <- .wait({+b(1)}, 2000, T); if (T < 1000) { .print("woken in time") } else { .print("woken late ", T) }; .stopMAS.
+!tellme <- .wait(100); .send(self, tell, b(1)).
