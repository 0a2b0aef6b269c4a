<PlusConfiguration version="2.1">
  <!-- EMTrust's built-in magneto-optic simulator, served the way PlusServer serves the
       hardware set. The simulator's geometry attributes go on the Device element. -->
  <DataCollection StartupDelaySec="0.0">
    <DeviceSet Name="EMTrust: built-in simulator"
               Description="Simulated Ascension 3DG, optical tracker, ultrasound and laparoscope, served over OpenIGTLink." />
    <Device Id="EMTrustSimulator" Type="EMTrustSimulator">
      <OutputChannels>
        <OutputChannel Id="EMTrustStream" />
      </OutputChannels>
    </Device>
  </DataCollection>

  <PlusOpenIGTLinkServer ListeningPort="18944" SendValidTransformsOnly="true"
                         OutputChannelId="EMTrustStream">
    <DefaultClientInfo>
      <MessageTypes>
        <Message Type="TRANSFORM" />
        <Message Type="IMAGE" />
      </MessageTypes>
      <TransformNames>
        <Transform Name="ShaftBodyToTracker" />
        <Transform Name="EmBodyToTracker" />
        <Transform Name="LapBodyToTracker" />
        <Transform Name="TelescopeToTracker" />
        <Transform Name="TipBodyToTracker" />
        <Transform Name="ShaftToEmTracker" />
        <Transform Name="TipToEmTracker" />
      </TransformNames>
      <ImageNames>
        <Image Name="Image" EmbeddedTransformToFrame="Image" />
        <Image Name="Video" EmbeddedTransformToFrame="Video" />
      </ImageNames>
    </DefaultClientInfo>
  </PlusOpenIGTLinkServer>

</PlusConfiguration>
