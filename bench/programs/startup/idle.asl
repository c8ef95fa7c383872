// does nothing
idle.
