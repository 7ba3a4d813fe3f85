// replay.js placeholder
