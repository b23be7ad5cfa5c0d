# lanegeo_sim (to be filled)
