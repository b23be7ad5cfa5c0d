<?xml version="1.0" encoding="UTF-8" ?>
<!--
  lanegeo discovery server profile (Fast DDS 2.9), for
      fastdds discovery -i 0 -x config/fastdds/discovery-server.xml
  Server id 0 (GUID prefix 44.53.00.5f.45.50.52.4f.53.49.4d.41, what discovery-client.xml and
  discovery-super-client.xml name) listening on 127.0.0.1:11811, UDPv4 on 127.0.0.1 only,
  builtin transports (every interface, shared memory) off: nothing leaves loopback.
  Command-line options win over this file (`-l ADDRESS -p PORT` move the listening locator,
  then the whitelist below must allow that address too). Without -x, `fastdds discovery`
  uses Fast DDS's builtin transports: UDPv4 on every interface and shared memory.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lanegeo_udp_discovery_server</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lanegeo_discovery_server" is_default_profile="true">
      <rtps>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lanegeo_udp_discovery_server</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
