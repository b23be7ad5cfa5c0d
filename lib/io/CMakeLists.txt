# lanegeo_io (to be filled)
