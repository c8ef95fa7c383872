link_grace(1000).   // a link back within 1 s is no loss
{ include("doctor_blink.asl") }
