this is not AgentSpeak and has no test labels
