<?xml version="1.0" encoding="UTF-8" ?>
<!-- SATYRR Fast DDS profiles (Fast DDS 2.9). QoS lives here, in the form Fast DDS users know.
     1 kHz / 833 Hz streams: best effort, keep-last 1, data-sharing off (measured on the dev
     machine: data-sharing at depth 1 lost 0.4-0.7 % of samples), a deadline and automatic
     liveliness so a silent peer shows up as DDS events. LinkStats: reliable, keep-last 8. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>satyrr_udpv4</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>1048576</sendBufferSize>
        <receiveBufferSize>1048576</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Both agents on one machine, over UDPv4 loopback only. Not Fast DDS's builtin shared
         memory transport: in 2.9.1 every send through it allocates on the writing thread
         (SharedMemTransport::copy_to_shared_buffer -> operator new, ~3 per write, measured
         with tests/support's allocation counter), and the agents write from their loop
         threads, where nothing may allocate (agents_do_not_allocate_in_loop_steps_test). -->
    <participant profile_name="satyrr_loopback">
      <rtps>
        <name>satyrr_loopback</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>satyrr_udpv4</transport_id></userTransports>
      </rtps>
    </participant>

    <!-- Both agents on one machine over UDPv4 loopback only (what the loss-injection tests
         use; now the same transports as satyrr_loopback, kept for their configs). -->
    <participant profile_name="satyrr_loopback_udp">
      <rtps>
        <name>satyrr_loopback_udp</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>satyrr_udpv4</transport_id></userTransports>
      </rtps>
    </participant>

    <!-- Two hosts over UDPv4 only: no shared memory (two network namespaces on one host
         share /dev/shm and would bypass the network under test), no multicast (often off on
         robot networks): listing a metatraffic unicast locator disables multicast discovery;
         the agent sets its port from the domain id and its participant id (robot 0, HMI 1).
         The YAML config may override the addresses (dds.interface_address, dds.initial_peers). -->
    <participant profile_name="satyrr_two_host_robot">
      <rtps>
        <name>satyrr_robot</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>satyrr_udpv4</transport_id></userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>10.10.0.2</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>10.10.0.1</address><port>7410</port></udpv4></locator>
            <locator><udpv4><address>10.10.0.1</address><port>7412</port></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- Two hosts over UDPv4 only: no shared memory (two network namespaces on one host
         share /dev/shm and would bypass the network under test), no multicast (often off on
         robot networks): listing a metatraffic unicast locator disables multicast discovery;
         the agent sets its port from the domain id and its participant id (robot 0, HMI 1).
         The YAML config may override the addresses (dds.interface_address, dds.initial_peers). -->
    <participant profile_name="satyrr_two_host_hmi">
      <rtps>
        <name>satyrr_hmi</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>satyrr_udpv4</transport_id></userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>10.10.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>10.10.0.2</address><port>7410</port></udpv4></locator>
            <locator><udpv4><address>10.10.0.2</address><port>7412</port></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- Discovery-server option (larger networks, no multicast): Fast DDS's own discovery
         server brokers discovery; data still flows peer to peer. Run the server on one
         computer (here the HMI's, 10.10.0.1, UDP 11811):
           fast-discovery-server -x satyrr_ds_server@/etc/satyrr/dds/satyrr_profiles.xml
         (Debian package fastdds-tools), and give the agents the client profiles. The GUID
         prefix below is the one `fast-discovery-server -i 0` uses. With a discovery server
         the DDS domain id does not separate systems: give each system its own server port.
         Change the address (and port) in all three profiles together. -->
    <participant profile_name="satyrr_ds_server">
      <rtps>
        <name>satyrr_ds_server</name>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>satyrr_udpv4</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>10.10.0.1</address><port>11811</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="satyrr_ds_client_robot">
      <rtps>
        <name>satyrr_robot</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>satyrr_udpv4</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>10.10.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="satyrr_ds_client_hmi">
      <rtps>
        <name>satyrr_hmi</name>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>satyrr_udpv4</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>10.10.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period></liveliness>
      </qos>
    </data_writer>
    <!-- Keep-last is per instance, and TeleopCommand has no key: one history shared by every
         writer. With depth 1 a flood from another writer would replace the real HMI's sample
         before the listener takes it. The listener takes each sample at arrival (a few µs,
         the robot's edge drops a foreign writer's sample first), so the history only fills
         while the listener is held up: depth 64 is 5.8 ms of a 10 kHz flood plus the 1 kHz
         stream (11 samples/ms) before any sample is dropped, above the listener's stalls at
         SCHED_FIFO 70 (tests/authority: the flood neither stales nor safe-stops the real
         stream). Samples are taken oldest first, so the slot still ends with the newest. -->
    <data_reader profile_name="command_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period></liveliness>
      </qos>
    </data_reader>
    <data_writer profile_name="state_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period></liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="state_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period></liveliness>
      </qos>
    </data_reader>
    <data_writer profile_name="force_feedback_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="force_feedback_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="passivity_port_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="passivity_port_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="hmi_state_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="hmi_state_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="link_stats_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>1000000</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="link_stats_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- OperatorControl is also the robot's e-stop check-in (every operator.checkin_period_s,
         0.05 s; the robot safe-stops after safety.operator_checkin_timeout_s, 0.5 s, without
         one). A lost sample holds the later ones back in the reliable reader until a writer
         heartbeat tells it the lost one is gone (keep-last 1): a 50 ms heartbeat period
         (Fast DDS's default is 3 s) repairs a loss within ~2 check-in periods. -->
    <data_writer profile_name="operator_control_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>1000000</nanosec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <!-- Depth 8, not 1: keep-last is shared by every writer of the (keyless) topic, so
         another participant's samples must not replace the controlling HMI's (an e-stop)
         before the listener has taken it (as command_reader). -->
    <data_reader profile_name="operator_control_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- satyrr/hello/ROBOT (idl/Hello.idl, never versioned): each agent's protocol and software
         version. Reliable and transient-local, keep-last 1 per instance (one instance per
         agent session), so a peer that starts later still reads every agent's hello. -->
    <data_writer profile_name="hello_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="hello_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- The recorder's readers (recorder/, satyrr_record): one per topic, matching its writers'
         QoS (best effort / reliable / reliable + transient local) with a deep history, so a
         sample is taken from the listener before the next can replace it. -->
    <data_reader profile_name="recorder_best_effort_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_reader profile_name="recorder_reliable_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_reader profile_name="recorder_durable_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
