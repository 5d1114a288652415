# hmi_agent
