// Has r2 but does not know plan p: it does not volunteer.
{ include("teamwork.asl") }
available_requirements([r2]).
