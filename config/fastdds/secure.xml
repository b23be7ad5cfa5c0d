<?xml version="1.0" encoding="UTF-8" ?>
<!--
  lanegeo secure profile: the loopback profile (loopback.xml: one UDPv4 transport on
  127.0.0.1, builtin transports off, unicast discovery) plus DDS Security 1.1's builtin
  plugins of Fast DDS 2.9:
    - authentication  DDS:Auth:PKI-DH        X.509 identity signed by the identity CA
    - access control  DDS:Access:Permissions governance + permissions, S/MIME signed by the
                                             permissions CA
    - cryptography    DDS:Crypto:AES-GCM-GMAC what the governance asks to encrypt or sign

  The file:// paths below are the service's enclave of a keystore installed at
  /etc/lanegeo/keystore (config/security/make-keystore.sh /etc/lanegeo/keystore), the
  layout of a ROS 2 SROS2 keystore. make-keystore.sh writes one copy of this profile per
  identity, with that enclave's absolute paths: enclaves/lanegeo/<name>/lanegeo-secure.xml.
  Use it with lanegeo-service / lanegeo --dds-profile FILE (or LANEGEO_DDS_PROFILE=FILE).
  Fast DDS reads file:// paths as given: they must be absolute.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>lanegeo_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="lanegeo_participant" is_default_profile="true">
      <rtps>
        <propertiesPolicy>
          <properties>
            <property>
              <name>dds.sec.auth.plugin</name>
              <value>builtin.PKI-DH</value>
            </property>
            <property>
              <name>dds.sec.auth.builtin.PKI-DH.identity_ca</name>
              <value>file:///etc/lanegeo/keystore/enclaves/lanegeo/service/identity_ca.cert.pem</value>
            </property>
            <property>
              <name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name>
              <value>file:///etc/lanegeo/keystore/enclaves/lanegeo/service/cert.pem</value>
            </property>
            <property>
              <name>dds.sec.auth.builtin.PKI-DH.private_key</name>
              <value>file:///etc/lanegeo/keystore/enclaves/lanegeo/service/key.pem</value>
            </property>
            <property>
              <name>dds.sec.access.plugin</name>
              <value>builtin.Access-Permissions</value>
            </property>
            <property>
              <name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name>
              <value>file:///etc/lanegeo/keystore/enclaves/lanegeo/service/permissions_ca.cert.pem</value>
            </property>
            <property>
              <name>dds.sec.access.builtin.Access-Permissions.governance</name>
              <value>file:///etc/lanegeo/keystore/enclaves/lanegeo/service/governance.p7s</value>
            </property>
            <property>
              <name>dds.sec.access.builtin.Access-Permissions.permissions</name>
              <value>file:///etc/lanegeo/keystore/enclaves/lanegeo/service/permissions.p7s</value>
            </property>
            <property>
              <name>dds.sec.crypto.plugin</name>
              <value>builtin.AES-GCM-GMAC</value>
            </property>
          </properties>
        </propertiesPolicy>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>lanegeo_udp_loopback</transport_id>
        </userTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
