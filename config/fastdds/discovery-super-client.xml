<?xml version="1.0" encoding="UTF-8" ?>
<!--
  lanegeo discovery-server SUPER_CLIENT profile (Fast DDS 2.9), for the fleet's shards
  (lanegeo-service --fleet --dds-profile <this file>) and for tools that must see every
  topic. Same as discovery-client.xml (127.0.0.1 only, server 0 at 127.0.0.1:11811, read
  its comments) except discoveryProtocol SUPER_CLIENT: the server sends a super client the
  discovery data of every participant and endpoint, not only of those on topics it uses.
  A shard needs that: it finds a vehicle by the vehicle's lane_markings writer
  (on_publisher_discovery) before it has any reader on that topic. With a plain CLIENT
  profile a shard found no vehicle (README "Deploy").
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lanegeo_udp_discovery_super_client</transport_id>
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
          <transport_id>lanegeo_udp_discovery_super_client</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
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
