<?xml version="1.0" encoding="UTF-8" ?>
<!--
  lanegeo discovery-server client profile (Fast DDS 2.9): discovery goes through a Fast DDS
  discovery server (`fastdds discovery`, Debian fastdds-tools) instead of every participant
  announcing itself to every other. For a fleet: the vehicles, replays and ROS 2 nodes use
  this file; the shards use discovery-super-client.xml (same transport, SUPER_CLIENT);
  the server runs with discovery-server.xml. README "Deploy", "A fleet: discovery server, shards, hosts".

  As shipped, everything is on 127.0.0.1 (server 127.0.0.1:11811), like loopback.xml:
  - One UDPv4 transport restricted to 127.0.0.1; the builtin transports (UDPv4 on every
    interface, shared memory) are off.
  - discoveryProtocol CLIENT with one RemoteServer: prefix 44.53.00.5f.45.50.52.4f.53.49.4d.41
    is what `fastdds discovery -i 0` uses (server id 0; the third byte is the id), the
    locator is the server's -l address and -p port. A server elsewhere: change the address
    in RemoteServer and the three 127.0.0.1 of this host (whitelist, unicast locators) to the
    interface that reaches it: docker/discovery-profile.sh writes such a copy per host.
  - A CLIENT learns only the endpoints on topics it uses itself (the server's topic filter,
    Discovery Server v2): enough for a vehicle, not for a shard, which must see every
    vehicle's lane_markings writer before it has a reader on it.
  - An explicit CLIENT/SUPER_CLIENT profile ignores ROS_DISCOVERY_SERVER (Fast DDS applies
    that variable only to participants whose profile says SIMPLE, e.g. loopback.xml).

  Use it from ROS 2 nodes too: FASTRTPS_DEFAULT_PROFILES_FILE=<this file>.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lanegeo_udp_discovery_client</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lanegeo_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lanegeo_udp_discovery_client</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
