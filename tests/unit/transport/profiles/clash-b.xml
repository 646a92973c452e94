<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test fixture: defines participant profile vfleet_test_clash (as does clash-a.xml): loading both in one process must be refused. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="vfleet_test_clash">
      <rtps>
        <useBuiltinTransports>true</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
